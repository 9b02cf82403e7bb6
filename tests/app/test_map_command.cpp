// `sawtooth map`: the cells' means over seeds from a hand-written aggregate.csv (only completed runs), the
// Markdown table, the errors a user meets, and the map's layout (panels side by side on the page, a signed
// value on a scale symmetric about 0).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "render/phase_map.h"
#include "tests/app/binary_test_support.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sawtooth_test_map_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

using test::slurp;
int sawtooth(const std::string& args, const fs::path& err) { return test::sawtoothWithStderr(args, err); }

// A 2 x 2 grid of frequency and amplitude, two seeds each; one run interrupted, which the map leaves out.
const char* kAggregate =
    "drive.frequency,drive.frequency_Hz,drive.amplitude,drive.amplitude_m,seed,q_mean,status,dx_cm_mean\n"
    "10 Hz,10,0.5 cm,0.005,1,70,completed,-0.002\n"
    "10 Hz,10,0.5 cm,0.005,2,74,completed,-0.004\n"
    "10 Hz,10,1 cm,0.01,1,40,completed,0.001\n"
    "10 Hz,10,1 cm,0.01,2,99,interrupted,0.5\n"
    "15 Hz,15,0.5 cm,0.005,1,20,completed,0.003\n"
    "15 Hz,15,0.5 cm,0.005,2,30,completed,0.005\n"
    "15 Hz,15,1 cm,0.01,1,5,completed,0.0\n"
    "15 Hz,15,1 cm,0.01,2,7,completed,0.0\n";

TEST(MapCommand, CellsAreMeansOverTheCompletedSeeds) {
  const fs::path d = tempDir("cells");
  std::ofstream(d / "aggregate.csv") << kAggregate;
  const std::string agg = "'" + (d / "aggregate.csv").string() + "'";
  ASSERT_EQ(sawtooth("map " + agg + " --x drive.frequency_Hz --y drive.amplitude_m --y-unit cm --value q_mean "
                     "--gamma 1,4 --speed 0.2 --mark '15 Hz,0.5 cm,Fig. 2' --out '" + (d / "q.png").string() +
                     "' --table '" + (d / "q.md").string() + "'", d / "err.txt"), 0)
      << slurp(d / "err.txt");
  EXPECT_TRUE(fs::exists(d / "q.png"));
  EXPECT_TRUE(fs::exists(d / "q.svg"));
  const std::string md = slurp(d / "q.md");
  // Means and sample SDs by hand: (70, 74) -> 72 +- 2.83; (20, 30) -> 25 +- 7.07; (5, 7) -> 6 +- 1.41; the
  // interrupted seed 2 at 10 Hz, 1 cm is not a result: that cell is seed 1's 40 alone.
  EXPECT_NE(md.find("| drive.amplitude [cm] \\ drive.frequency_Hz | 10 | 15 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.5 | 72 ± 2.8 (n = 2) | 25 ± 7.1 (n = 2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 40 (n = 1) | 6 ± 1.4 (n = 2) |"), std::string::npos) << md;
}

// --classes: each cell's state from its seeds (app/tools/phase_classes.h, whose rules
// test_phase_classes.cpp checks verdict by verdict), read from the same runs as the map.
TEST(MapCommand, ClassesGiveEachCellItsStateFromTheSeeds) {
  const fs::path d = tempDir("classes");
  std::ofstream(d / "aggregate.csv")
      << "drive.frequency,drive.frequency_Hz,drive.amplitude,drive.amplitude_m,seed,q_mean,status,dx_cm_mean,dy_cm_mean\n"
         // 10 Hz, 0.5 cm: q 80 +- 2.48, dx -190 +- 12.4 mm, dy 2 +- 2.48 mm (95 %, 3 seeds): separates.
         "10 Hz,10,0.5 cm,0.005,1,80,completed,-0.190,0.002\n"
         "10 Hz,10,0.5 cm,0.005,2,81,completed,-0.195,0.003\n"
         "10 Hz,10,0.5 cm,0.005,3,79,completed,-0.185,0.001\n"
         // 15 Hz, 0.5 cm: q 11, dy 20 +- 4.97 mm: layered.
         "15 Hz,15,0.5 cm,0.005,1,10,completed,0.060,0.020\n"
         "15 Hz,15,0.5 cm,0.005,2,12,completed,0.065,0.022\n"
         "15 Hz,15,0.5 cm,0.005,3,11,completed,0.055,0.018\n"
         // 10 Hz, 1 cm: one completed seed (the second was interrupted): no interval.
         "10 Hz,10,1 cm,0.01,1,70,completed,-0.150,0.001\n"
         "10 Hz,10,1 cm,0.01,2,99,interrupted,0.5,0.5\n";
  ASSERT_EQ(sawtooth("map '" + (d / "aggregate.csv").string() + "' --x drive.frequency_Hz --y drive.amplitude_m "
                     "--y-unit cm --value q_mean --out '" + (d / "q.png").string() + "' --classes '" +
                     (d / "classes.md").string() + "'", d / "err.txt"), 0)
      << slurp(d / "err.txt");
  const std::string md = slurp(d / "classes.md");
  EXPECT_NE(md.find("| 0.5 | separates | layered |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | one seed: separates | (no run) |"), std::string::npos) << md;
  // An aggregate without the columns a state needs: exit 2, naming the file and the column.
  std::ofstream(d / "bare.csv") << kAggregate;
  EXPECT_EQ(sawtooth("map '" + (d / "bare.csv").string() + "' --x drive.frequency_Hz --y drive.amplitude_m --value "
                     "q_mean --out '" + (d / "b.png").string() + "' --classes '" + (d / "b.md").string() + "'",
                     d / "err.txt"),
            2);
  EXPECT_NE(slurp(d / "err.txt").find("no column 'dy_cm_mean'"), std::string::npos) << slurp(d / "err.txt");
}

TEST(MapCommand, ErrorsNameTheFileAndWhatIsWrong) {
  const fs::path d = tempDir("errors");
  std::ofstream(d / "aggregate.csv") << kAggregate;
  const std::string agg = "'" + (d / "aggregate.csv").string() + "'";
  const std::string out = " --out '" + (d / "m.png").string() + "'";
  EXPECT_EQ(sawtooth("map " + agg + " --x drive.frequency_Hz --y drive.amplitude_m --value lacey" + out, d / "e1.txt"), 2);
  EXPECT_NE(slurp(d / "e1.txt").find("aggregate.csv: no column 'lacey'"), std::string::npos) << slurp(d / "e1.txt");
  // The written values are text: the map needs the SI columns.
  EXPECT_EQ(sawtooth("map " + agg + " --x drive.frequency --y drive.amplitude_m --value q_mean" + out, d / "e2.txt"), 2);
  EXPECT_NE(slurp(d / "e2.txt").find("map the SI columns"), std::string::npos) << slurp(d / "e2.txt");
  // Gamma lines need a frequency and an amplitude.
  EXPECT_EQ(sawtooth("map " + agg + " --x drive.amplitude_m --y drive.frequency_Hz --value q_mean --gamma 1" + out,
                     d / "e3.txt"), 2);
  EXPECT_NE(slurp(d / "e3.txt").find("--gamma needs --x a frequency column"), std::string::npos) << slurp(d / "e3.txt");
  EXPECT_EQ(sawtooth("map " + agg + " --x drive.frequency_Hz --y drive.amplitude_m --value q_mean --mark 15" + out,
                     d / "e4.txt"), 2);
  EXPECT_NE(slurp(d / "e4.txt").find("--mark expects X,Y[,LABEL]"), std::string::npos) << slurp(d / "e4.txt");
  EXPECT_FALSE(fs::exists(d / "m.png"));
}

TEST(PhaseMap, PanelsSideBySideAndASignedScaleSymmetricAboutZero) {
  const fs::path d = tempDir("layout");
  PhaseMapSpec spec;
  spec.title = "dx";
  spec.colourLabel = "dx [cm]";
  for (int k = 0; k < 2; ++k) {
    PhaseMapPanel p;
    p.title = k == 0 ? "horizontal" : "vertical";
    p.x = {4, 6, 8};
    p.y = {0.1, 0.5, 1.0};
    p.value = {-0.3, 0.1, 0.2, 0.0, 0.5, NAN, 0.1, 0.1, 0.1};
    spec.panels.push_back(p);
  }
  spec.diverging = true;
  const PhaseMapLayout L = drawPhaseMap(spec, (d / "m.png").string());
  ASSERT_EQ(L.panels.size(), 2u);
  EXPECT_LT(L.panels[0][2], L.panels[1][0]);  // the first ends before the second begins
  for (const auto& p : L.panels) {
    EXPECT_GE(p[0], 0);
    EXPECT_LE(p[2], L.pageWidth);
    EXPECT_GE(p[1], 0);
    EXPECT_LE(p[3], L.pageHeight);
  }
  EXPECT_DOUBLE_EQ(L.valueHi, 0.5);   // the largest magnitude
  EXPECT_DOUBLE_EQ(L.valueLo, -0.5);  // white is 0
  spec.panels[1].value.pop_back();
  EXPECT_THROW(drawPhaseMap(spec, (d / "bad.png").string()), std::runtime_error);
}

}  // namespace
}  // namespace saw
