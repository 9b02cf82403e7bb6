// `sawtooth import liggghts` on hand-written dumps whose observables are computed by hand: the container
// frame (the dump's x minus the walls' displacement), q (eq. 4), dx_cm (eq. 5), the half counts, exits
// through the gates (seen outside, or gone between two dumps), inserted beads; and the dump reader's
// refusals.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "app/interchange/liggghts_dump.h"
#include "app/interchange/liggghts_import.h"

namespace saw {
namespace {

// Two teeth of 4.3 cm: length 8.6 cm, midline 4.3 cm. 15 Hz, x0 = 5 mm; dt chosen so that step 1000 is
// t = 1/60 s, a quarter period: the walls have moved by x0 (1 - cos(pi/2)) = 5 mm.
Scene tinyScene() {
  Scene s = paperDefaultScene();
  s.container.teeth = 2;
  s.solver.dt = 1.0 / 60000;
  return s;
}

std::string frame(long step, const std::vector<std::string>& rows) {
  std::string s = "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n" + std::to_string(rows.size()) +
                  "\nITEM: BOX BOUNDS ff ff ff\n-0.012 0.1\n-0.012 0.2\n-0.003 0.01\n"
                  "ITEM: ATOMS id type x y z vx vy vz radius\n";
  for (const std::string& r : rows) s += r + "\n";
  return s;
}

TEST(LiggghtsImport, HandComputedObservablesInTheContainerFrame) {
  const Scene s = tinyScene();
  // Species 0 steel (heavy, type 1), 1 plastic (light, type 2). Frame 1 at t = 1/60 s: container x =
  // dump x - 0.005. Atom 4's dump x (0.046) is right of the midline, its container x (0.041) left of it.
  const std::string text =
      frame(0, {"1 1 0.010 0.03 0.0033 0 0 0 0.003", "2 1 0.020 0.03 0.0033 0 0 0 0.003",
                "3 1 0.030 0.03 0.0033 0 0 0 0.003", "4 2 0.041 0.03 0.0033 0 0 0 0.003",
                "5 2 0.060 0.03 0.0033 0 0 0 0.003", "6 2 0.070 0.03 0.0033 0 0 0 0.003"}) +
      frame(1000, {"1 1 -0.002 0.03 0.0033 0 0 0 0.003",  // container x = -7 mm: left through the left gate
                   "2 1 0.025 0.03 0.0033 0 0 0 0.003", "3 1 0.035 0.03 0.0033 1 0 0 0.003",
                   "4 2 0.046 0.03 0.0033 0 0 0 0.003", "6 2 0.080 0.03 0.0033 0 0 0 0.003",
                   "7 1 0.050 0.10 0.0033 0 0 0 0.003"});  // 5 gone (last seen right), 7 inserted
  const std::vector<DumpFrame> frames = parseDumpText(text, "hand.dump");
  ASSERT_EQ(frames.size(), 2u);
  const LiggghtsImport im = importLiggghtsFrames(s, s.solver.dt, 0, 1, frames);
  ASSERT_EQ(im.series.size(), 2u);

  // t = 0: no displacement. Left (x < 0.043): steel 1, 2, 3 and plastic 4; right: plastic 5, 6.
  const Sample& a = im.series[0];
  EXPECT_EQ(a.t, 0);
  EXPECT_EQ(a.nLeftHeavy, 3);
  EXPECT_EQ(a.nLeftLight, 1);
  EXPECT_EQ(a.nRightHeavy, 0);
  EXPECT_EQ(a.nRightLight, 2);
  EXPECT_NEAR(a.q, 100.0 * (2 + 2) / 6, 1e-12);                          // (|0-2| + |3-1|) / 6
  EXPECT_NEAR(a.dxCm, (0.041 + 0.060 + 0.070) / 3 - 0.020, 1e-15);       // light mean - heavy mean
  EXPECT_EQ(a.nBeads, 6);
  EXPECT_EQ(a.containerX, -s.drive.amplitude);                           // X(0) = -x0

  // t = 1/60 s, container x = dump x - 5 mm: 1 outside (left exit), 2 at 0.020, 3 at 0.030, 4 at 0.041,
  // 6 at 0.075, 7 at 0.045 (steel, right). 5 vanished, last at 0.060: a right exit.
  const Sample& b = im.series[1];
  EXPECT_NEAR(b.t, 1.0 / 60, 1e-15);
  EXPECT_EQ(b.nLeftHeavy, 2);
  EXPECT_EQ(b.nLeftLight, 1);
  EXPECT_EQ(b.nRightHeavy, 1);
  EXPECT_EQ(b.nRightLight, 1);
  EXPECT_NEAR(b.q, 100.0 * (0 + 1) / 5, 1e-9);                           // (|1-1| + |2-1|) / 5
  EXPECT_NEAR(b.dxCm, (0.041 + 0.075) / 2 - (0.020 + 0.030 + 0.045) / 3, 1e-9);
  EXPECT_EQ(b.exitedLeftHeavy, 1);
  EXPECT_EQ(b.exitedRightLight, 1);
  EXPECT_EQ(b.exitedLeftLight + b.exitedRightHeavy, 0);
  EXPECT_NEAR(b.qExit, 100.0 * (1 + 1) / 2, 1e-12);                      // one heavy left, one light right
  EXPECT_EQ(b.inserted, 1);
  EXPECT_EQ(b.nBeads, 5);
  EXPECT_NEAR(b.containerX, 0, 1e-15);                                   // X(T/4) = -x0 cos(pi/2)
  // Atom 3 moves at 1 m/s: the only kinetic energy, 1/2 m v^2 of a steel bead.
  const Species& steel = s.species[0];
  EXPECT_NEAR(b.kineticEnergy, 0.5 * steel.density * kPi * std::pow(steel.diameter, 3) / 6, 1e-15);
  EXPECT_TRUE(std::isnan(b.maxOverlapOverD));
  EXPECT_EQ(im.initialBeads, 6);
  EXPECT_EQ(im.exited, 2);
  EXPECT_EQ(im.vanished, 1);
}

// LIGGGHTS numbers an inserted atom one above the highest id present, so after the highest-numbered bead
// has left, the next inserted bead has its id: back inside the cell, it is a new bead, not the old one.
TEST(LiggghtsImport, AnIdBackInsideTheCellAfterItsExitIsAnInsertedBead) {
  Scene s = tinyScene();
  s.drive.amplitude = 0;  // container frame = dump frame
  const std::string text = frame(0, {"1 1 0.010 0.03 0.0033 0 0 0 0.003", "2 2 0.020 0.03 0.0033 0 0 0 0.003"}) +
                           frame(100, {"1 1 0.010 0.03 0.0033 0 0 0 0.003", "2 2 -0.004 0.03 0.0033 0 0 0 0.003"}) +
                           frame(200, {"1 1 0.010 0.03 0.0033 0 0 0 0.003"}) +
                           frame(300, {"1 1 0.010 0.03 0.0033 0 0 0 0.003", "2 1 0.045 0.10 0.0033 0 0 0 0.003"});
  const LiggghtsImport im = importLiggghtsFrames(s, s.solver.dt, 0, 1, parseDumpText(text, "reuse.dump"));
  ASSERT_EQ(im.series.size(), 4u);
  EXPECT_EQ(im.exited, 1) << "bead 2 left once (seen outside), and is not counted again when it is gone";
  EXPECT_EQ(im.series[1].exitedLeftLight, 1);
  EXPECT_EQ(im.series[3].inserted, 1);
  EXPECT_EQ(im.series[3].nBeads, 2);
  EXPECT_EQ(im.series[3].nRightHeavy, 1) << "the new bead 2 is steel (type 1), right of the midline";
}

TEST(LiggghtsImport, RefusesAnAtomTypeThatIsNoSpecies) {
  const Scene s = tinyScene();
  const std::vector<DumpFrame> frames = parseDumpText(frame(0, {"1 3 0.01 0.03 0.003 0 0 0 0.003"}), "wall.dump");
  EXPECT_THROW(importLiggghtsFrames(s, s.solver.dt, 0, 1, frames), std::runtime_error);
}

TEST(LiggghtsDump, NamesTheFileAndLineOfBadInput) {
  auto message = [](const std::string& text) {
    try {
      parseDumpText(text, "bad.dump");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("ITEM: TIMESTEP\nten\n"), "bad.dump:2: expected a time step (an integer), found 'ten'");
  const std::string good = frame(5, {"1 1 0.01 0.03 0.003 0 0 0 0.003"});
  EXPECT_NE(message(good.substr(0, good.size() - 10)).find("bad.dump:10: expected 9 values"), std::string::npos);
  std::string nan = good;
  nan.replace(nan.find("0.01 "), 4, "nan ");
  EXPECT_NE(message(nan).find("expected a finite coordinate, found 'nan'"), std::string::npos);
  std::string noX = good;
  noX.replace(noX.find(" x y z"), 6, " a b c");
  EXPECT_NE(message(noX).find("lack 'x'"), std::string::npos);
  EXPECT_EQ(message(good + good.substr(0, 40)).find("bad.dump:"), 0u);
}

// `sawtooth ARGS` with stderr and stdout together in the returned text; code: its exit status.
std::string sawtooth(const std::string& args, int& code) {
  const std::string log = (std::filesystem::temp_directory_path() /
                           ("sawtooth_import_test_" + std::to_string(getpid()) + ".log")).string();
  const int status = std::system((std::string("'") + SAWTOOTH_BINARY + "' " + args + " >'" + log + "' 2>&1").c_str());
  code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove(log);
  return ss.str();
}

// Dumps of a 300-bead, 6-tooth export read with a 200-bead, 5-tooth scene (or another drive frequency)
// gave observables of a cell the deck never ran, with exit 0.
TEST(LiggghtsImport, RefusesASceneThatDiffersFromTheExportsNamingEachKey) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_import_scene_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string scene = std::string("'") + SAWTOOTH_TEST_DATA + "/../scenes/quickstart.yaml'";
  const std::string settle = " --set 'solver.settle_time=2 ms'";
  int code = -1;
  const std::string exported = sawtooth("export liggghts " + scene + " --out '" + dir.string() + "'" + settle, code);
  ASSERT_EQ(code, 0) << exported;
  // One dump frame beside the export's record, as LIGGGHTS would write it.
  std::ofstream(dir / "dump.0.liggghts") << frame(0, {"1 1 0.010 0.03 0.0033 0 0 0 0.003",
                                                      "2 2 0.200 0.03 0.0033 0 0 0 0.003"});
  const std::string imp = "import liggghts '" + dir.string() + "' --scene " + scene + settle + " --out '";

  // The export's scene and --set options: imported.
  const std::string same = sawtooth(imp + (dir / "same").string() + "'", code);
  EXPECT_EQ(code, 0) << same;

  // Another drive: refused with exit 2, the key and both values named, nothing written.
  const std::string drive = sawtooth(imp + (dir / "drive").string() + "' --set drive.frequency=10Hz", code);
  EXPECT_EQ(code, 2) << drive;
  EXPECT_EQ(drive.rfind("sawtooth import: error: ", 0), 0u) << drive;
  EXPECT_NE(drive.find("found 1 key that differs; drive.frequency: export 15, import 10; "), std::string::npos) << drive;
  EXPECT_NE(drive.find("--scene-mismatch-ok"), std::string::npos) << drive;
  EXPECT_FALSE(fs::exists(dir / "drive"));

  // Another cell: each key that differs.
  const std::string cell = sawtooth(imp + (dir / "cell").string() +
                                        "' --set container.teeth=5 --set species[0].count=100 --set species[1].count=100",
                                    code);
  EXPECT_EQ(code, 2) << cell;
  for (const char* key : {"container.teeth: export 6, import 5", "species[0].count: export 150, import 100",
                          "species[1].count: export 150, import 100"})
    EXPECT_NE(cell.find(key), std::string::npos) << key << " in " << cell;
  EXPECT_FALSE(fs::exists(dir / "cell"));

  // --scene-mismatch-ok imports and lists the differences in run.json.
  const std::string ok =
      sawtooth(imp + (dir / "ok").string() + "' --set drive.frequency=10Hz --scene-mismatch-ok", code);
  ASSERT_EQ(code, 0) << ok;
  std::ifstream in(dir / "ok" / "run.json");
  const nlohmann::json run = nlohmann::json::parse(in);
  ASSERT_TRUE(run.contains("scene_mismatch")) << run.dump();
  EXPECT_EQ(run["scene_mismatch"],
            nlohmann::json::parse(R"([{"key": "drive.frequency", "export": 15, "import": 10}])"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saw
