// The binary's exit codes (app/main.cpp, docs/EXIT_CODES.md), through the binary itself: bad command
// lines and bad input exit with 2 and a message, an output that cannot be written with 4, nothing
// reaches std::terminate (abort would be 134). And `sawtooth run` and `sawtooth render` of that run's
// particle state stamp the same scene hash into their PNGs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/cli/exit_codes.h"
#include "app/run/json_file.h"
#include "render/png_io.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sawtooth_test_exit_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

struct Outcome {
  int code = -1;
  std::string output;  // stdout and stderr
};

// Runs the binary with the given arguments (no quoting needed: the test paths have no spaces).
Outcome runBinary(const fs::path& dir, const std::string& args) {
  const fs::path log = dir / "log.txt";
  const std::string cmd = std::string(SAWTOOTH_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  o.output = text.str();
  return o;
}

std::string chunk(const PngFile& png, const std::string& key) {
  for (const auto& [k, v] : png.text)
    if (k == key) return v;
  return {};
}

const std::string kState =
    "id,species,x,y,z,vx,vy,vz,wx,wy,wz\n"
    "0,steel,0.05,0.02,0.0033,0,0,0,0,0,0\n"
    "1,plastic,0.07,0.02,0.0033,0,0,0,0,0,0\n";

TEST(ExitCodes, BadCommandLinesExitTwoWithAMessage) {
  const fs::path d = tempDir("usage");
  EXPECT_EQ(runBinary(d, "").code, 2);
  const Outcome unknown = runBinary(d, "frobnicate");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("unknown command 'frobnicate'"), std::string::npos) << unknown.output;
  const Outcome render = runBinary(d, "render");
  EXPECT_EQ(render.code, 2);
  EXPECT_NE(render.output.find("usage: sawtooth render"), std::string::npos) << render.output;
  // A value std::stoi would have thrown on: a usage error, not an uncaught exception (134).
  const Outcome bench = runBinary(d, "bench --threads many");
  EXPECT_EQ(bench.code, 2) << bench.output;
  EXPECT_NE(bench.output.find("'many'"), std::string::npos) << bench.output;
  EXPECT_EQ(runBinary(d, "bench-render --fast").code, 2);
  EXPECT_EQ(runBinary(d, "check").code, 2);
  EXPECT_EQ(runBinary(d, "sweep --jobs 0 x.yaml").code, 2);
  EXPECT_EQ(runBinary(d, "--version").code, 0);
}

TEST(ExitCodes, BadInputTwoUnwritableOutputFour) {
  const fs::path d = tempDir("io");
  std::ofstream(d / "scene.yaml") << "name: exitcodes\n";
  std::ofstream(d / "state.csv") << kState;
  std::ofstream(d / "bad.csv") << kState << "2,steel,0.09,0.02";  // cut off mid-row
  const std::string scene = " --scene " + (d / "scene.yaml").string() + " --width 64 --height 48";
  EXPECT_EQ(runBinary(d, "render " + (d / "state.csv").string() + scene + " --out " + (d / "ok.png").string()).code, 0);
  const Outcome bad = runBinary(d, "render " + (d / "bad.csv").string() + scene + " --out " + (d / "x.png").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find((d / "bad.csv").string() + ":4"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(d / "x.png"));
  const Outcome missingScene = runBinary(d, "check " + (d / "none.yaml").string());
  EXPECT_EQ(missingScene.code, 2) << missingScene.output;
  const Outcome unwritable =
      runBinary(d, "render " + (d / "state.csv").string() + scene + " --out " + (d / "no/such/folder/x.png").string());
  EXPECT_EQ(unwritable.code, 4) << unwritable.output;
  EXPECT_NE(unwritable.output.find("cannot write"), std::string::npos) << unwritable.output;
}

TEST(SceneHash, RunSnapshotAndRenderOfItsStateCarryTheSameHash) {
  const fs::path d = tempDir("hash");
  // A tiny scene: 20 beads, 3 ms simulated, one snapshot at the end, no movie.
  std::ofstream(d / "tiny.yaml")
      << "name: tiny\ninclude: " << SAWTOOTH_SOURCE_DIR << "/scenes/defaults.yaml\n"
      << "container: {teeth: 2, height: 8 cm}\n"
         "gates: {left: {open_time: never}, right: {open_time: never}}\n"
         "species: [{name: steel, count: 10}, {name: plastic, count: 10}]\n"
         "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: 0.003 s, settle_time: 0.001 s}\n"
         "output: {render: true, movie: false, width: 96, height: 64, snapshots: [end]}\n";
  const fs::path out = d / "out";
  const Outcome run = runBinary(d, "run " + (d / "tiny.yaml").string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(run.code, 0) << run.output;
  const fs::path state = out / "particles_0.003.csv", snapshot = out / "snapshot_0.003.png";
  ASSERT_TRUE(fs::exists(state) && fs::exists(snapshot)) << run.output;
  const fs::path rendered = d / "rendered.png";
  const Outcome render = runBinary(d, "render " + state.string() + " --scene " + (d / "tiny.yaml").string() +
                                          " --out " + rendered.string() + " --width 96 --height 64");
  ASSERT_EQ(render.code, 0) << render.output;
  const std::string a = chunk(readPng(snapshot.string()), "sawtooth:scene-hash");
  const std::string b = chunk(readPng(rendered.string()), "sawtooth:scene-hash");
  EXPECT_EQ(a.size(), 16u);
  EXPECT_EQ(a, b);
  // And it is the hash run.json records.
  EXPECT_EQ(jsonString(readJsonFileOrNull((out / "run.json").string()), {"scene_hash"}), a);
}

// docs/EXIT_CODES.md is the table's text, and `sawtooth help exit-codes --markdown` prints it.
TEST(ExitCodes, TheDocIsWrittenFromTheTable) {
  std::ifstream in(std::string(SAWTOOTH_TEST_DATA) + "/../docs/EXIT_CODES.md", std::ios::binary);
  ASSERT_TRUE(in) << "docs/EXIT_CODES.md is missing; write it with: sawtooth help exit-codes --markdown > docs/EXIT_CODES.md";
  std::ostringstream doc;
  doc << in.rdbuf();
  EXPECT_EQ(doc.str(), exitCodesMarkdown())
      << "docs/EXIT_CODES.md differs from app/cli/exit_codes.cpp; regenerate it with: "
         "sawtooth help exit-codes --markdown > docs/EXIT_CODES.md";
  const fs::path d = tempDir("doc");
  const Outcome md = runBinary(d, "help exit-codes --markdown");
  EXPECT_EQ(md.code, 0);
  EXPECT_EQ(md.output, exitCodesMarkdown());
  EXPECT_EQ(runBinary(d, "help exit-codes --html").code, 2);
}

// Every code the table lists appears in the help line and the doc's table, once; the codes the program
// returns are the table's.
TEST(ExitCodes, TheHelpLineAndTheTableAgree) {
  const fs::path d = tempDir("help");
  const Outcome help = runBinary(d, "--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find(exitCodesHelp()), std::string::npos) << help.output;
  const std::string md = exitCodesMarkdown();
  std::set<int> codes;
  for (const ExitCodeRow& r : exitCodeTable()) {
    EXPECT_TRUE(codes.insert(r.code).second) << r.code << " twice";
    EXPECT_NE(md.find("| " + std::to_string(r.code) + " | " + r.meaning + " |"), std::string::npos) << r.code;
    EXPECT_NE(exitCodesHelp(10000).find(std::to_string(r.code)), std::string::npos) << r.code;
    EXPECT_EQ(exitCodeMeaning(r.code), r.meaning);
  }
  for (int c : {kExitOk, kExitDiffers, kExitBadInput, kExitNumericalAbort, kExitOutputFailed, kExitStaleBaseline,
                kExitInternal, kExitCannotStart, exitForSignal(SIGHUP), exitForSignal(SIGINT), exitForSignal(SIGTERM)})
    EXPECT_TRUE(codes.count(c)) << c << " is returned but not in the table";
  EXPECT_EQ(signalOfExit(exitForSignal(SIGTERM)), SIGTERM);
  EXPECT_EQ(signalOfExit(kExitInternal), 0);
  EXPECT_EQ(exitCodeMeaning(99), "exit 99");
}

}  // namespace
}  // namespace saw
