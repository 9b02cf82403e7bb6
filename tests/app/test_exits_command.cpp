// `sawtooth exits` on hand-written exits.csv and run.json files whose rates, purities, q and residence
// times follow by hand; the errors a user meets.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/app/binary_test_support.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

using test::slurp;
int sawtooth(const std::string& args, const fs::path& err) { return test::sawtoothWithStderr(args, err); }

void writeRun(const fs::path& dir, const std::string& exits) {
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << R"({"time_simulated_s": 30, "scene": {"species": [{"name": "steel", "density": 7714},
    {"name": "plastic", "density": 822}], "gates": {"left": {"open_time": 10}, "right": {"open_time": 10}}}})";
  std::ofstream(dir / "exits.csv") << "id,species,origin,inserted_t,exit_t,gate,residence_s\n" << exits;
}

// Window [20 s, 30 s]. Run a: left 4 inlet plastic (residence 8) and 1 initial steel, right 3 inlet steel
// (12) and 1 inlet plastic (6); one plastic left at 15 s, before the window. Run b: left 2 inlet plastic
// (10), right 2 inlet steel (14). Left collects plastic, right steel.
//   left rate, all: a 5/10 = 0.5, b 0.2 beads/s: 0.35 +- 0.15 (SD 0.212 / sqrt 2)
//   right purity, all: a 3/4 = 75 %, b 100 %: 87.5 +- 12.5
//   q, all (eq. 4): a (|1 - 4| + |3 - 1|) / 9 = 55.6 %, b 100 %: 77.8 +- 22.2
//   inlet-born share: a 8/9 = 88.9 %, b 100 %
//   residence of inlet-born steel beads: a 12, b 14: 13 +- 1; light: a (4 x 8 + 6) / 5 = 7.6, b 10
//   steady_state's drift (r2 - r1) / r over the halves (20, 25] and (25, 30] of the window: a has its 9
//   exits in the first, r1 = 1.8, r2 = 0, r = 0.9 beads/s: -2; b 0.4, 0.4: 0; mean -1 +- 1, whose 90 %
//   interval (t = 6.31) straddles the rule's +-0.1: inconclusive
TEST(ExitsCommand, RatesPuritiesQAndResidenceByHand) {
  const fs::path d = fs::temp_directory_path() / "sawtooth_test_exits_command";
  fs::remove_all(d);
  std::string a = "1,plastic,initial,,15,left,15\n";
  for (int k = 0; k < 4; ++k) a += std::to_string(200 + k) + ",plastic,inlet,14,22,left,8\n";
  a += "2,steel,initial,,23,left,23\n";
  for (int k = 0; k < 3; ++k) a += std::to_string(300 + k) + ",steel,inlet,12,24,right,12\n";
  a += "400,plastic,inlet,19,25,right,6\n";
  std::string b;
  for (int k = 0; k < 2; ++k) b += std::to_string(200 + k) + ",plastic,inlet,12,22,left,10\n";
  for (int k = 0; k < 2; ++k) b += std::to_string(300 + k) + ",steel,inlet,12,26,right,14\n";
  writeRun(d / "a", a);
  writeRun(d / "b", b);
  ASSERT_EQ(sawtooth("exits '" + (d / "a").string() + "' '" + (d / "b").string() + "' --out '" + (d / "out").string() +
                     "' --from 20 --bin 5 --claims '" + SAWTOOTH_SOURCE_DIR + "/scenes/claims.yaml'", d / "err.txt"), 0)
      << slurp(d / "err.txt");
  const std::string md = slurp(d / "out" / "exit_streams.md");
  EXPECT_NE(md.find("over [20 s, 30 s] of 2 runs (gates open from 10 s)"), std::string::npos) << md;
  EXPECT_NE(md.find("| left gate's exit rate, all | beads/s | 0.35 ± 0.15 | 2 | 0.5 | 0.2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| right gate's purity (steel), all | % | 87.5 ± 12.5 | 2 | 75 | 100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| q of the exit streams (eq. 4), all | % | 77.8 ± 22.2 | 2 | 55.6 | 100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| inlet-born share of the exits | % | 94.4 ± 5.56 | 2 | 88.9 | 100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| mean residence of inlet-born steel beads | s | 13 ± 1 | 2 | 12 | 14 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| mean residence of inlet-born plastic beads | s | 8.8 ± 1.2 | 2 | 7.6 | 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| steady_state | all beads | -1 ± 1 share of the rate |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **inconclusive** |"), std::string::npos) << md;
  for (const char* f : {"exit_rate.png", "exit_rate.svg", "purity.png", "residence.png", "exit_streams.csv"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
}

TEST(ExitsCommand, ErrorsNameTheFile) {
  const fs::path d = fs::temp_directory_path() / "sawtooth_test_exits_command_errors";
  fs::remove_all(d);
  fs::create_directories(d / "norun");
  EXPECT_EQ(sawtooth("exits '" + (d / "norun").string() + "' --out '" + (d / "out").string() + "'", d / "e1.txt"), 2);
  EXPECT_NE(slurp(d / "e1.txt").find("norun/run.json: missing or not a run record"), std::string::npos) << slurp(d / "e1.txt");
  writeRun(d / "a", "1,steel,initial,,12,left,12\n");
  EXPECT_EQ(sawtooth("exits '" + (d / "a").string() + "' --out '" + (d / "out").string() + "' --from 40", d / "e2.txt"), 2);
  EXPECT_NE(slurp(d / "e2.txt").find("--from must lie before the runs' end (30 s)"), std::string::npos) << slurp(d / "e2.txt");
}

}  // namespace
}  // namespace saw
