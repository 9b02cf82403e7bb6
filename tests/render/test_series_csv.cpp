// series.csv's one implementation (render/series_table.h): the contract header and row bytes (the
// expected text is what printf's %.10g and plain integers give, the format every run has written), the
// exact round trip at 17 digits that the trade-off cache uses, and the in-memory table of a run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "render/series_table.h"

namespace saw {
namespace {

Sample filledSample() {
  Sample s;
  s.t = 0.01;
  s.q = 12.345678901234;
  s.qExit = 50;
  s.dxCm = -1.2345e-5;
  s.nLeftHeavy = 1, s.nLeftLight = 2, s.nRightHeavy = 3, s.nRightLight = 4;
  s.exitedLeftHeavy = 5, s.exitedLeftLight = 6, s.exitedRightHeavy = 7, s.exitedRightLight = 8;
  s.nBeads = 300;
  s.kineticEnergy = 3.14159e-7;
  s.maxOverlapOverD = 0.0123456789012;
  s.containerX = -0.0049999999;
  s.containerY = 0;
  s.inserted = 9;
  s.minStepsPerCollision = 25.5;
  s.energyResidual = 1.0 / 3.0;
  return s;  // qExitWindow stays NaN
}

TEST(SeriesCsv, HeaderAndRowBytesAreTheContract) {
  // The first 21 columns and their bytes are the contract; later columns are appended after them.
  const std::string contract =
      "t,q,q_exit,dx_cm,n_left_heavy,n_left_light,n_right_heavy,n_right_light,"
      "exited_left_heavy,exited_left_light,exited_right_heavy,exited_right_light,"
      "n_beads,kinetic_energy,max_overlap_over_d,container_x,container_y,"
      "q_exit_window,inserted,min_steps_per_collision,energy_residual";
  const std::string bedState =
      "dy_cm,q_signed,lacey_m,lacey_beads_per_cell,y_cm_heavy,y_cm_light,vx_heavy,vy_heavy,vx_light,vy_light,"
      "temperature_heavy,temperature_light,rot_temperature_heavy,rot_temperature_light,bed_height,"
      "packing_fraction_bed,packing_fraction_heavy,packing_fraction_light,"
      "exit_rate_left_heavy,exit_rate_left_light,exit_rate_right_heavy,exit_rate_right_light";
  EXPECT_EQ(seriesCsvHeader(), contract + "," + bedState);
  const std::string nans = ",NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN";
  EXPECT_EQ(formatSeriesRow(Sample{}), "0,NaN,NaN,NaN,0,0,0,0,0,0,0,0,0,0,0,0,0,NaN,0,NaN,NaN" + nans);
  EXPECT_EQ(formatSeriesRow(filledSample()),
            "0.01,12.3456789,50,-1.2345e-05,1,2,3,4,5,6,7,8,300,3.14159e-07,0.0123456789,-0.0049999999,0,"
            "NaN,9,25.5,0.3333333333" + nans);
  const Sample two[2] = {Sample{}, filledSample()};
  EXPECT_EQ(seriesCsvText(two), seriesCsvHeader() + "\n" + formatSeriesRow(two[0]) + "\n" +
                                    formatSeriesRow(two[1]) + "\n");
}

TEST(SeriesCsv, SeventeenDigitsRoundTripExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Sample> series(50, filledSample());
  for (std::size_t i = 0; i < series.size(); ++i) {
    series[i].t = 0.01 * static_cast<double>(i);
    series[i].q = 100 * u(rng);
    series[i].dxCm = 1e-3 * u(rng);
    series[i].energyResidual = u(rng);
    series[i].nBeads = static_cast<int>(i);
  }
  const std::vector<Sample> back =
      samplesFromTable(parseSeriesCsv(seriesCsvText(series, kExactDigits), "cache_series.csv"));
  ASSERT_EQ(back.size(), series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    EXPECT_EQ(formatSeriesRow(back[i], kExactDigits), formatSeriesRow(series[i], kExactDigits));
    EXPECT_EQ(std::memcmp(&back[i].q, &series[i].q, sizeof(double)), 0);
    EXPECT_TRUE(std::isnan(back[i].qExitWindow));
    EXPECT_EQ(back[i].nBeads, series[i].nBeads);
  }
  // A table with only some of the columns (an older cache) fills those and leaves the defaults.
  const std::vector<Sample> part = samplesFromTable(parseSeriesCsv("t,q,extra\n0.5,20,1\n", "part.csv"));
  ASSERT_EQ(part.size(), 1u);
  EXPECT_EQ(part[0].q, 20);
  EXPECT_TRUE(std::isnan(part[0].dxCm));
}

TEST(SeriesCsv, TableOfARunHasEveryColumn) {
  const Sample one[1] = {filledSample()};
  const SeriesTable t = tableFromSamples(one);
  ASSERT_EQ(t.columns.size(), seriesColumns().size());
  EXPECT_EQ(t.values[static_cast<std::size_t>(t.column("dx_cm"))][0], -1.2345e-5);
  EXPECT_EQ(t.values[static_cast<std::size_t>(t.column("exited_right_light"))][0], 8);
  EXPECT_TRUE(std::isnan(t.values[static_cast<std::size_t>(t.column("q_exit_window"))][0]));
}

}  // namespace
}  // namespace saw
