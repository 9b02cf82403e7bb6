// `sawtooth field` reads field files back as grids, and a panel of several runs (seed1+seed2) draws
// their node-wise mean: velocities weighted by each run's density (a velocity field is a per-mass
// average, so the mean of two seeds is their momentum over their mass), packing fractions plain.
// The expected values are the weighted means worked by hand from the two synthetic files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/tools/field_table.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

// A 2 × 2 grid of 1 cm cells; each node's (density, packing fraction, vx, vy, packing_fraction_heavy, vx_heavy).
void writeRun(const fs::path& dir, const double (&rows)[4][6], bool otherGrid = false) {
  fs::create_directories(dir / "fields");
  std::ofstream f(dir / "fields/fields_mean.csv");
  f << "x,y,density,packing_fraction,vx,vy,packing_fraction_heavy,vx_heavy\n";
  const double cell = otherGrid ? 0.02 : 0.01;
  for (int k = 0; k < 4; ++k) {
    f << cell * (0.5 + k % 2) << "," << cell * (0.5 + k / 2);
    for (double v : rows[k]) f << "," << v;
    f << "\n";
  }
  std::ofstream(dir / "fields/outline.csv") << "x,y\n0,0\n0.02,0\n0.02,0.02\n0,0.02\n0,0\n";
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sawtooth_field_table_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const double kRunA[4][6] = {{1000, 0.6, 0.10, 0.0, 0.3, 0.2},
                            {2000, 0.5, -0.2, 0.1, 0.5, 1.0},
                            {0, 0.0, NAN, NAN, 0.0, NAN},
                            {500, 0.2, 0.3, -0.3, 0.0, NAN}};
const double kRunB[4][6] = {{3000, 0.4, 0.30, 0.2, 0.1, 0.6},
                            {2000, 0.7, 0.2, -0.1, 0.0, NAN},
                            {0, 0.0, NAN, NAN, 0.0, NAN},
                            {1500, 0.6, -0.1, 0.1, 0.2, 0.5}};

TEST(FieldTable, MeanOfRunsWeighsVelocitiesByDensityAndAveragesPackingPlainly) {
  const fs::path d = freshDir("mean");
  writeRun(d / "a", kRunA);
  writeRun(d / "b", kRunB);
  const FieldTable one = readFieldTable((d / "a").string(), "fields_mean.csv");
  EXPECT_EQ(one.nx, 2);
  EXPECT_EQ(one.ny, 2);
  EXPECT_DOUBLE_EQ(one.cell, 0.01);
  EXPECT_EQ(one.outline.size(), 5u);
  const FieldTable m = meanFieldTable({(d / "a").string(), (d / "b").string()}, "fields_mean.csv");
  const auto& vx = fieldColumn(m, "vx");
  const auto& vy = fieldColumn(m, "vy");
  const auto& nu = fieldColumn(m, "packing_fraction");
  const auto& rho = fieldColumn(m, "density");
  const auto& vxh = fieldColumn(m, "vx_heavy");
  // Node 0: (1000 × 0.1 + 3000 × 0.3) / 4000 = 0.25; vy (0 + 600) / 4000 = 0.15; ν (0.6 + 0.4) / 2.
  EXPECT_NEAR(vx[0], 0.25, 1e-12);
  EXPECT_NEAR(vy[0], 0.15, 1e-12);
  EXPECT_NEAR(nu[0], 0.5, 1e-12);
  EXPECT_NEAR(rho[0], 2000, 1e-9);
  // The heavy velocity by the heavy packing fraction: (0.3 × 0.2 + 0.1 × 0.6) / 0.4 = 0.3.
  EXPECT_NEAR(vxh[0], 0.3, 1e-12);
  // Node 1: equal densities give the plain mean 0; the heavy beads of run b are absent (ν_h = 0): run a's value.
  EXPECT_NEAR(vx[1], 0.0, 1e-12);
  EXPECT_NEAR(vxh[1], 1.0, 1e-12);
  // Node 2 is empty in both runs: no velocity, not a zero one.
  EXPECT_TRUE(std::isnan(vx[2]));
  EXPECT_NEAR(nu[2], 0.0, 1e-12);
  // Node 3: (500 × 0.3 − 1500 × 0.1) / 2000 = 0; vy (−150 + 150) / 2000 = 0; the heavy from run b alone.
  EXPECT_NEAR(vx[3], 0.0, 1e-12);
  EXPECT_NEAR(vxh[3], 0.5, 1e-12);
  // The grid is the runs' grid, not averaged into something else.
  EXPECT_DOUBLE_EQ(fieldColumn(m, "x")[1], 0.015);
  fs::remove_all(d);
}

TEST(FieldTable, RunsOnAnotherGridAreRefusedByName) {
  const fs::path d = freshDir("grid");
  writeRun(d / "a", kRunA);
  writeRun(d / "other", kRunB, true);
  try {
    meanFieldTable({(d / "a").string(), (d / "other").string()}, "fields_mean.csv");
    FAIL() << "a mean over two grids was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("other/fields/fields_mean.csv: another grid"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// Every map's colour bar names its quantity and unit: no bare column identifier for a quantity we write.
TEST(FieldTable, EveryWrittenQuantityHasAColourBarLabelWithItsUnit) {
  EXPECT_EQ(fieldMapQuantity("stress_yy").label, "σ#dyy#u [Pa]");
  EXPECT_EQ(fieldMapQuantity("contact_stress_xy").label, "contact σ#dxy#u [Pa]");
  EXPECT_EQ(fieldMapQuantity("kinetic_stress_xx").label, "kinetic σ#dxx#u [Pa]");
  const FieldMapQuantity heavy = fieldMapQuantity("vx_heavy");
  EXPECT_EQ(heavy.label, "V#dx#u of the heavy beads [mm/s]");
  EXPECT_EQ(heavy.scale, 1000);  // m/s to mm/s
  // Dimensional quantities carry their unit; every written column gets words, never its identifier.
  for (const char* q : {"speed", "vx", "vy", "granular_temperature", "density", "vy_light", "stress_xy", "stress_yx",
                        "contact_stress_yy"})
    EXPECT_NE(fieldMapQuantity(q).label.find('['), std::string::npos) << q << ": " << fieldMapQuantity(q).label;
  for (const char* q : {"packing_fraction", "packing_fraction_heavy", "packing_fraction_light", "concentration_light",
                        "vx_light", "kinetic_stress_xy", "stress_yy"})
    EXPECT_EQ(fieldMapQuantity(q).label.find(q), std::string::npos) << q << ": " << fieldMapQuantity(q).label;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FieldTable, FieldCommandDrawsTheMeanOfAPanelsRuns) {
  const fs::path d = freshDir("command");
  writeRun(d / "a", kRunA);
  writeRun(d / "b", kRunB);
  writeRun(d / "other", kRunB, true);
  const std::string bin = SAWTOOTH_BINARY;
  const std::string base = bin + " field " + (d / "a").string() + "+" + (d / "b").string() + " " + (d / "a").string();
  ASSERT_EQ(std::system((base + " --labels 'mean,one' --out " + (d / "m.png").string() + " > " + (d / "log").string() +
                         " 2>&1").c_str()), 0) << readAll(d / "log");
  EXPECT_GT(fs::file_size(d / "m.png"), 1000u);
  const std::string bad = bin + " field " + (d / "a").string() + "+" + (d / "other").string() + " --out " +
                          (d / "bad.png").string() + " > " + (d / "badlog").string() + " 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
  EXPECT_NE(readAll(d / "badlog").find("another grid"), std::string::npos) << readAll(d / "badlog");
  EXPECT_FALSE(fs::exists(d / "bad.png"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace saw
