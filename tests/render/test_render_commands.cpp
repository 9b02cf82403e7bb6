// The command front ends: compare's results (0 match, 1 differ) and diff image, render of a saved
// state, plot and panel, and the typed errors they throw on bad arguments or missing files (main maps
// them to exit codes; tests/app/test_exit_codes.cpp checks those through the binary).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "app/run/particle_csv.h"
#include "app/run/particle_state_io.h"
#include "app/scene/scene_reader.h"
#include "render/particle_state.h"
#include "sim/container_geometry.h"
#include "app/tools/render_commands.h"
#include "app/scene/scene_error.h"
#include "app/cli/usage_error.h"
#include "render_fixtures.h"

namespace saw {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sawtooth_test_cmd_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(CompareCommand, ExitCodes) {
  const std::string dir = tempDir("compare");
  Image a(64, 48);
  Image b = a;
  b.fillRect(20, 20, 30, 30, {0, 0, 0});  // 100 bad pixels
  writePng(dir + "/a.png", a);
  writePng(dir + "/b.png", b);
  writePng(dir + "/small.png", Image(32, 32));
  EXPECT_EQ(runCompareCommand({dir + "/a.png", dir + "/a.png"}), 0);
  EXPECT_EQ(runCompareCommand({dir + "/a.png", dir + "/b.png", "--diff", dir + "/diff.png"}), 1);
  EXPECT_TRUE(std::filesystem::exists(dir + "/diff.png"));
  EXPECT_EQ(runCompareCommand({dir + "/a.png", dir + "/b.png", "--tolerance", "100"}), 0);
  EXPECT_EQ(runCompareCommand({dir + "/a.png", dir + "/b.png", "--tolerance", "99"}), 1);
  EXPECT_EQ(runCompareCommand({dir + "/a.png", dir + "/small.png"}), 1);
  // Errors are thrown for main to map (app/main.cpp): usage and unreadable input both exit with 2.
  EXPECT_THROW(runCompareCommand({dir + "/a.png", dir + "/missing.png"}), std::runtime_error);
  EXPECT_THROW(runCompareCommand({dir + "/a.png"}), UsageError);
  EXPECT_THROW(runCompareCommand({dir + "/a.png", dir + "/b.png", "--tolerance", "x"}), UsageError);
  EXPECT_THROW(runCompareCommand({dir + "/a.png", dir + "/b.png", "--bogus"}), UsageError);
}

TEST(RenderCommand, DrawsASavedState) {
  const std::string dir = tempDir("render");
  const Scene scene = test::fixtureScene(0);
  writeParticleState(dir + "/particles_31.000.csv", test::latticeBed(0, 200, true), scene);
  std::ofstream(dir + "/scene.yaml") << "name: cmdtest\n";
  const std::string out = dir + "/state.png";
  ASSERT_EQ(runRenderCommand({dir + "/particles_31.000.csv", "--scene", dir + "/scene.yaml", "--out", out,
                              "--width", "320", "--height", "180", "--frame", "container"}),
            0);
  const PngFile png = readPng(out);
  EXPECT_EQ(png.image.width, 320);
  EXPECT_EQ(png.image.height, 180);
  bool haveTime = false, haveHash = false;
  for (const auto& [k, v] : png.text) {
    haveTime |= k == "sawtooth:time" && v == "31";
    haveHash |= k == "sawtooth:scene-hash" && v.size() == 16;
  }
  EXPECT_TRUE(haveTime);
  EXPECT_TRUE(haveHash);
}

// A state's q follows from the state (eq. 4 over the container halves), so a still of it shows q; a
// state drawn with a scene whose walls cut through its beads is the wrong scene, and render says so.
TEST(RenderCommand, ShowsTheStatesQAndWarnsOfBeadsInsideWalls) {
  const std::string dir = tempDir("render_q");
  std::ofstream(dir + "/scene.yaml") << "name: cmdtest\n";
  const Scene scene = readScene(dir + "/scene.yaml");
  const Container& c = scene.container;
  const Real L = c.length(), above = c.toothHeight + 0.01, r = 0.003;
  // The highest point of the first tooth, and a bead whose centre is 4 mm below it, in the tooth.
  Real xTooth = 0;
  for (Real x = 0; x < c.period; x += c.period / 200)
    if (baseHeight(c, x) > baseHeight(c, xTooth)) xTooth = x;
  ParticleState s;
  const auto add = [&](int id, int species, Real x, Real y) {
    s.id.push_back(id), s.species.push_back(species), s.x.push_back(x), s.y.push_back(y);
    s.z.push_back(c.gap / 2), s.radius.push_back(r);
  };
  add(0, 0, 0.10 * L, above);  // steel left
  add(1, 0, 0.15 * L, above);
  add(2, 1, 0.85 * L, above);  // plastic right
  add(3, 1, 0.90 * L, above);
  add(4, 1, xTooth, baseHeight(c, xTooth) - 0.004);  // plastic, left, inside the tooth
  // Left |2 - 1| + right |0 - 2| over 5 beads.
  const Sample q = sampleOfState(s, scene, 0);
  EXPECT_DOUBLE_EQ(q.q, 100.0 * 3 / 5);
  EXPECT_EQ(q.nLeftHeavy, 2);
  EXPECT_EQ(q.nLeftLight, 1);
  EXPECT_EQ(stateFitOf(s, scene).insideWalls, 1);
  EXPECT_EQ(stateFitOf(s, scene).firstInside, 4);

  writeParticleState(dir + "/particles_0.000.csv", s, scene);
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int code = runRenderCommand({dir + "/particles_0.000.csv", "--scene", dir + "/scene.yaml", "--out",
                                     dir + "/state.png", "--width", "160", "--height", "90"});
  const std::string out = testing::internal::GetCapturedStdout(), err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 0);
  EXPECT_NE(out.find("q = 60.0 %"), std::string::npos) << out;
  EXPECT_NE(err.find("1 of 5 beads lie inside the walls of scene 'cmdtest' (e.g. id 4"), std::string::npos) << err;

  // Beads where the scene's walls are not cut: no warning. One bead far away: a warning of its own.
  ParticleState fits = s;
  fits.y.back() = above;
  EXPECT_EQ(stateFitOf(fits, scene).insideWalls, 0);
  fits.x.back() = 1e6;
  EXPECT_EQ(stateFitOf(fits, scene).insideWalls, 0);
  EXPECT_EQ(stateFitOf(fits, scene).farOutside, 1);
}

TEST(RenderCommand, BadInputThrowsTheTypedErrors) {
  const std::string dir = tempDir("render_bad");
  std::ofstream(dir + "/scene.yaml") << "name: cmdtest\n";
  std::ofstream(dir + "/bad_scene.yaml") << "container: {teeth: many}\n";
  std::ofstream(dir + "/bad_state.csv") << "id,species,x,y,z,vx,vy,vz,wx,wy,wz\n0,glass,0.1,0.05,0,0,0,0,0,0,0\n";
  const std::string out = dir + "/x.png";
  const std::string scene = dir + "/scene.yaml", badScene = dir + "/bad_scene.yaml";
  EXPECT_THROW(runRenderCommand({dir + "/missing.csv", "--scene", scene, "--out", out}), ParticleCsvError);
  EXPECT_THROW(runRenderCommand({dir + "/bad_state.csv", "--scene", scene, "--out", out}), ParticleCsvError);
  EXPECT_THROW(runRenderCommand({dir + "/bad_state.csv", "--scene", badScene, "--out", out}), SceneError);
  EXPECT_THROW(runRenderCommand({dir + "/bad_state.csv", "--out", out}), UsageError);
  EXPECT_THROW(runRenderCommand({dir + "/bad_state.csv", "--scene", dir + "/scene.yaml", "--out", out, "--frame", "x"}),
               UsageError);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(PlotCommand, WritesAndRejects) {
  const std::string dir = tempDir("plot");
  std::ofstream(dir + "/series.csv") << "t,q\n0,nan\n0.5,10\n1,20\n1.5,25\n";
  EXPECT_EQ(runPlotCommand({dir + "/series.csv", "--y", "q", "--out", dir + "/q.svg", "--title", "test"}), 0);
  EXPECT_GT(std::filesystem::file_size(dir + "/q.svg"), 1000u);
  EXPECT_THROW(runPlotCommand({dir + "/series.csv", "--y", "nope", "--out", dir + "/q.png"}), std::runtime_error);
  EXPECT_THROW(runPlotCommand({dir + "/missing.csv", "--y", "q", "--out", dir + "/q.png"}), std::runtime_error);
  EXPECT_THROW(runPlotCommand({dir + "/series.csv", "--out", dir + "/q.png"}), UsageError);
  EXPECT_THROW(runPlotCommand({dir + "/series.csv", "--y", "q", "--out", dir + "/q.png", "--labels", "a,b"}),
               UsageError);
  // A PNG plot carries the provenance chunks, the scene hash from the run.json beside the series, and
  // comes with its SVG.
  // (read by the one run.json reader, app/run/run_record.h: a record has a status word).
  std::ofstream(dir + "/run.json") << R"({"status": "completed", "scene_hash": "00000000deadbeef"})";
  EXPECT_EQ(runPlotCommand({dir + "/series.csv", "--y", "q", "--out", dir + "/p.png"}), 0);
  std::map<std::string, std::string> text;
  for (const auto& [k, v] : readPng(dir + "/p.png").text) text[k] = v;
  EXPECT_EQ(text["sawtooth:scene-hash"], "00000000deadbeef");
  EXPECT_FALSE(text["sawtooth:commit"].empty());
  EXPECT_FALSE(text["sawtooth:version"].empty());
  EXPECT_GT(std::filesystem::file_size(dir + "/p.svg"), 1000u);
}

// A sweep's aggregate.csv: any column against the swept parameter, mean +- std over the completed seeds.
TEST(PlotCommand, AggregateColumnAgainstTheSweptParameter) {
  const std::string dir = tempDir("plot_aggregate");
  std::ofstream(dir + "/aggregate.csv")
      << "drive.frequency,drive.frequency_Hz,seed,q_mean,q_final,dx_cm_final,q_exit_final,runtime_s,status\n"
         "10 Hz,10,1,40,41,0.01,nan,3,completed\n10 Hz,10,2,44,45,0.012,nan,3,completed\n"
         "15 Hz,15,1,50,52,0.02,nan,3,completed\n15 Hz,15,2,90,90,0.5,nan,3,failed\n";
  const std::string out = dir + "/q.png";
  EXPECT_EQ(runPlotCommand({dir + "/aggregate.csv", "--y", "q_mean", "--out", out}), 0);
  EXPECT_GT(std::filesystem::file_size(out), 2000u);
  EXPECT_EQ(runPlotCommand({dir + "/aggregate.csv", "--y", "dx_cm_final", "--x", "drive.frequency_Hz", "--out", out}), 0);
  // The column as written holds words: the message names the SI column. Thrown for main (exit 2).
  EXPECT_THROW(runPlotCommand({dir + "/aggregate.csv", "--y", "q_mean", "--x", "drive.frequency", "--out", out}),
               std::runtime_error);
  EXPECT_THROW(runPlotCommand({dir + "/aggregate.csv", "--y", "nope", "--out", out}), std::runtime_error);
  EXPECT_THROW(runPlotCommand({dir + "/aggregate.csv", "--y", "q_mean", "--err", "q_final", "--out", out}),
               UsageError);
}

TEST(PanelCommand, WritesAGrid) {
  const std::string dir = tempDir("panel");
  for (const char* n : {"a", "b", "c"}) writePng(dir + "/" + n + ".png", Image(80, 45, {200, 220, 240}));
  EXPECT_EQ(runPanelCommand({dir + "/a.png", dir + "/b.png", dir + "/c.png", "--cols", "3", "--letters", "--out",
                             dir + "/panel.png"}),
            0);
  EXPECT_EQ(readPng(dir + "/panel.png").image.width, 3 * 80 + 4 * 8);
  // The panel carries the provenance chunks, with the scene hash its images share.
  for (const char* n : {"d", "e"})
    writePng(dir + "/" + n + ".png", Image(80, 45), provenanceChunks("still", "00000000cafef00d", 1.0));
  EXPECT_EQ(runPanelCommand({dir + "/d.png", dir + "/e.png", "--out", dir + "/de.png"}), 0);
  std::map<std::string, std::string> text;
  for (const auto& [k, v] : readPng(dir + "/de.png").text) text[k] = v;
  EXPECT_EQ(text["sawtooth:scene-hash"], "00000000cafef00d");
  EXPECT_FALSE(text["sawtooth:commit"].empty());
  // One label per image, either form; a wrong count or both forms are errors (thrown for main: exit 2).
  EXPECT_EQ(runPanelCommand({dir + "/a.png", dir + "/b.png", "--labels", "κ = 0;κ = 0.2", "--out", dir + "/l.png"}), 0);
  EXPECT_EQ(runPanelCommand({dir + "/a.png", dir + "/b.png", "--label", "x", "--label", "y", "--out", dir + "/m.png"}), 0);
  EXPECT_GT(readPng(dir + "/l.png").image.height, 45 + 2 * 8);  // the label band above the images
  EXPECT_THROW(runPanelCommand({dir + "/a.png", dir + "/b.png", "--labels", "only one", "--out", dir + "/p.png"}),
               UsageError);
  EXPECT_THROW(runPanelCommand({dir + "/a.png", "--labels", "a", "--label", "b", "--out", dir + "/p.png"}), UsageError);
  EXPECT_THROW(runPanelCommand({dir + "/a.png", dir + "/missing.png", "--out", dir + "/p.png"}), std::runtime_error);
  EXPECT_THROW(runPanelCommand({dir + "/a.png", "--cols", "0", "--out", dir + "/p.png"}), UsageError);
}

}  // namespace
}  // namespace saw
