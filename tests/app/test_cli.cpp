// The command line as a user meets it: the sawtooth binary (SAWTOOTH_BINARY) run for every command
// with --help, with a bad option, misspelt, and with --version; the scene warnings of `check`; a run of a
// few steps: its NaN observables and what it says of a folder that holds a run; and the README's first
// scene and set-up lines.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command_usage.h"
#include "app/run/provenance.h"
#include "app/scene/scene_warnings.h"
#include "sim/scene.h"

namespace saw {
namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `sawtooth ARGS` with stdout and stderr captured separately, in files named after this process
// (ctest -j runs the tests of this file in parallel processes).
Outcome sawtooth(const std::string& args) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string stem = "sawtooth_cli_test_" + std::to_string(getpid());
  const std::string out = (dir / (stem + ".out")).string(), err = (dir / (stem + ".err")).string();
  const std::string cmd =
      std::string("'") + SAWTOOTH_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(out);
  o.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return o;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Cli, EveryCommandPrintsItsUsageForHelp) {
  for (const CommandUsage& c : commandUsages()) {
    SCOPED_TRACE(c.name);
    for (const char* flag : {"--help", "-h"}) {
      const Outcome o = sawtooth(std::string(c.name) + " " + flag);
      EXPECT_EQ(o.code, 0) << o.err;
      EXPECT_EQ(o.out, usageText(c.name));
      EXPECT_EQ(o.err, "");
    }
    // --help wins wherever it stands, so that it never starts a run or a benchmark.
    const Outcome late = sawtooth(std::string(c.name) + " A.yaml --out /nonexistent/x --help");
    EXPECT_EQ(late.code, 0);
    EXPECT_EQ(late.out, usageText(c.name));
    const Outcome viaHelp = sawtooth(std::string("help ") + c.name);
    EXPECT_EQ(viaHelp.code, 0);
    EXPECT_EQ(viaHelp.out, usageText(c.name));
  }
}

TEST(Cli, ABadOptionIsNamedThenTheUsageFollowsWithExit2) {
  for (const CommandUsage& c : commandUsages()) {
    SCOPED_TRACE(c.name);
    const Outcome o = sawtooth(std::string(c.name) + " --no-such-option");
    EXPECT_EQ(o.code, 2);
    EXPECT_TRUE(contains(o.err, "'--no-such-option'")) << o.err;
    EXPECT_TRUE(contains(o.err, std::string("usage: sawtooth ") + c.name)) << o.err;
    EXPECT_EQ(o.err.rfind(std::string("sawtooth ") + c.name + ": error: ", 0), 0u) << o.err;
    EXPECT_EQ(o.out, "");
  }
}

// Every error, whatever raised it, starts "sawtooth COMMAND: error: " (a run's error lines said "error: ",
// a bad command line "sawtooth CMD: ", a scene error "sawtooth CMD: error: ").
TEST(Cli, EveryErrorStartsWithTheCommandAndError) {
  const std::string missing = "/nonexistent/scene.yaml";
  for (const std::string cmd : {"run", "check", "export liggghts", "sweep"}) {
    SCOPED_TRACE(cmd);
    const Outcome o = sawtooth(cmd + " " + missing + (cmd == "export liggghts" ? " --out /tmp/x" : ""));
    EXPECT_EQ(o.code, 2);
    const std::string name = cmd.substr(0, cmd.find(' '));
    EXPECT_EQ(o.err.rfind("sawtooth " + name + ": error: ", 0), 0u) << o.err;
  }
  const Outcome none = sawtooth("");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.err.rfind("sawtooth: error: no command given", 0), 0u) << none.err;
}

TEST(Cli, AMisspeltOptionGetsASuggestion) {
  const Outcome o = sawtooth("bench --size 500");
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(contains(o.err, "unknown option '--size'; did you mean '--sizes'?")) << o.err;
  const Outcome q = sawtooth("sweep scene.yaml --qiuck");
  EXPECT_EQ(q.code, 2);
  EXPECT_TRUE(contains(q.err, "did you mean '--quick'?")) << q.err;
}

TEST(Cli, BadOptionValuesSayWhatWasExpected) {
  const Outcome t = sawtooth("bench --threads two");
  EXPECT_EQ(t.code, 2);
  EXPECT_TRUE(contains(t.err, "--threads expects an integer from 1 to 1024, found 'two'")) << t.err;
  const Outcome i = sawtooth("bench --integrator rk4");
  EXPECT_EQ(i.code, 2);
  EXPECT_TRUE(contains(i.err, "--integrator expects gear5 or verlet, found 'rk4'")) << i.err;
  const Outcome j = sawtooth("sweep scene.yaml --jobs 0");
  EXPECT_EQ(j.code, 2);
  EXPECT_TRUE(contains(j.err, "--jobs expects an integer from 1")) << j.err;
  const Outcome m = sawtooth("bench --steps");
  EXPECT_EQ(m.code, 2);
  EXPECT_TRUE(contains(m.err, "--steps needs a value")) << m.err;
}

TEST(Cli, AMisspeltCommandSuggestsTheNearestOne) {
  const Outcome o = sawtooth("rnu scenes/quickstart.yaml");
  EXPECT_EQ(o.code, 2);
  // The suggestion and where to look, not the whole usage.
  EXPECT_EQ(o.err, "sawtooth: error: unknown command 'rnu'; did you mean 'run'?\nsee `sawtooth --help`\n");
  const Outcome far = sawtooth("xyzzyplugh");
  EXPECT_EQ(far.code, 2);
  EXPECT_TRUE(contains(far.err, "the commands are run, check")) << far.err;
  EXPECT_FALSE(contains(far.err, "usage:")) << far.err;
  const Outcome help = sawtooth("help rnu");
  EXPECT_EQ(help.code, 2);
  EXPECT_EQ(help.err, "sawtooth help: error: unknown command 'rnu'; did you mean 'run'?\nsee `sawtooth --help`\n");
}

TEST(Cli, TopLevelHelpListsEveryCommandAndItsOptions) {
  const Outcome o = sawtooth("--help");
  EXPECT_EQ(o.code, 0);
  for (const CommandUsage& c : commandUsages())
    EXPECT_TRUE(contains(o.out, std::string("sawtooth ") + c.name)) << c.name;
  // Options that the parsers accept, each listed in the synopsis.
  for (const char* opt : {"--time T", "--supersample N", "--no-caption", "[--quick] [--quiet]", "[--compose-only]",
                          "--report FILE", "--scenes DIR", "--threshold T", "--letters", "--err COLUMN"})
    EXPECT_TRUE(contains(o.out, opt)) << opt;
  const Outcome none = sawtooth("");
  EXPECT_EQ(none.code, 2);
  EXPECT_TRUE(contains(none.err, "usage:"));
}

// The commit is the one `git rev-parse --short HEAD` gives in the source tree (the build refreshes it),
// or "unknown" when the source is not a git checkout.
TEST(Cli, VersionNamesTheBuildCommit) {
  const Outcome o = sawtooth("--version");
  EXPECT_EQ(o.code, 0);
  EXPECT_TRUE(contains(o.out, std::string("sawtooth ") + SAWTOOTH_VERSION)) << o.out;
  const Outcome git = [] {
    Outcome g;
    const std::string cmd = std::string("git -C '") + SAWTOOTH_SOURCE_DIR + "' rev-parse --short HEAD 2>/dev/null";
    if (FILE* p = popen(cmd.c_str(), "r")) {
      char buf[128];
      while (std::fgets(buf, sizeof buf, p)) g.out += buf;
      g.code = pclose(p);
    }
    while (!g.out.empty() && (g.out.back() == '\n' || g.out.back() == ' ')) g.out.pop_back();
    return g;
  }();
  if (git.code == 0 && !git.out.empty()) {
    EXPECT_TRUE(contains(o.out, "commit " + git.out)) << o.out << " vs " << git.out;
    EXPECT_EQ(buildCommit(), git.out);
  } else {
    EXPECT_TRUE(contains(o.out, "commit unknown")) << o.out;
  }
  EXPECT_EQ(buildCommitLabel(), buildCommit() + (buildDirty() ? "-dirty" : ""));
  EXPECT_TRUE(contains(o.out, buildDirty() ? "uncommitted changes" : buildCommit() == "unknown" ? "unknown" : "clean"));
}

// A run of a few steps of the quickstart into dir (settling and shaking 10 ms each, no images).
Outcome shortQuickstart(const std::string& dir, const std::string& sets = "") {
  return sawtooth("run " + std::string(SAWTOOTH_TEST_DATA) + "/../scenes/quickstart.yaml --out '" + dir +
                  "' --no-render --quiet --set 'solver.settle_time=0.01 s' --set 'solver.duration=0.01 s' "
                  "--set 'output.snapshots=[end]' " + sets);
}

// The values of one column of a series.csv.
std::vector<std::string> seriesColumn(const std::string& path, const std::string& name) {
  std::istringstream in(slurp(path));
  std::string line;
  std::vector<std::string> out;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto col = std::find(header.begin(), header.end(), name) - header.begin();
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (long k = 0; k <= col && std::getline(row, cell, ','); ++k) {}
    out.push_back(cell);
  }
  return out;
}

// Two species of one density gave a q and a dx_cm of species 0 against species 1 as if heavy and light.
TEST(RunOutputs, HeavyAndLightUndefinedWriteNaNWithAWarning) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("sawtooth_cli_nan_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  const Outcome o = shortQuickstart(dir, "--set species.plastic.density=7714");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(contains(o.err, "warning: species: q, q_exit and dx_cm are NaN")) << o.err;
  for (const char* column : {"q", "dx_cm"}) {
    const std::vector<std::string> values = seriesColumn(dir + "/series.csv", column);
    ASSERT_FALSE(values.empty()) << column;
    for (const std::string& v : values) EXPECT_EQ(v, "NaN") << column;
  }
  const Outcome check = sawtooth("check " + std::string(SAWTOOTH_TEST_DATA) +
                                 "/../scenes/quickstart.yaml --set species.plastic.density=7714");
  EXPECT_TRUE(contains(check.out, "warning: species: q, q_exit and dx_cm are NaN")) << check.out;
  std::filesystem::remove_all(dir);
}

// 30 fps sees a 15 Hz drive at phases 0 and pi only; check says so, naming output.fps. 'auto' and
// an fps incommensurate with the drive do not warn.
TEST(SceneWarnings, MovieSamplingTheDriveAtFewPhasesIsAWarning) {
  EXPECT_EQ(sampledDrivePhases(30, 15), 2);
  EXPECT_EQ(sampledDrivePhases(60, 15), 4);
  EXPECT_EQ(sampledDrivePhases(120, 15), 8);
  EXPECT_EQ(sampledDrivePhases(30, 10), 3);
  EXPECT_EQ(sampledDrivePhases(10, 5.7), kManyPhases);  // 57/100: 100 phases
  Scene s = paperDefaultScene();
  s.drive.frequency = 15;
  s.output.fps = 30;
  s.output.slowMotion = 1;
  const auto w = sceneWarnings(s, 0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(contains(w[0], "output.fps = 30 Hz samples the 15 Hz drive at 2 phases")) << w[0];
  s.output.fps = 0;  // auto
  s.output.slowMotion = 0;
  EXPECT_TRUE(sceneWarnings(s, 0).empty());
  s.output.fps = 31;
  EXPECT_TRUE(sceneWarnings(s, 0).empty());
  s.output.fps = 30;
  s.output.movie = false;  // no movie, nothing to warn about
  EXPECT_TRUE(sceneWarnings(s, 0).empty());
}

TEST(SceneWarnings, MoreThreadsThanCoresIsAWarningNamingTheKey) {
  Scene s = paperDefaultScene();
  s.solver.threads = 4;
  const auto w = sceneWarnings(s, 2);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(contains(w[0], "solver.threads = 4 is more than the 2 cores")) << w[0];
  EXPECT_TRUE(sceneWarnings(s, 4).empty());
  EXPECT_TRUE(sceneWarnings(s, 0).empty());  // core count unknown: nothing to compare with
  s.solver.threads = 1;
  EXPECT_TRUE(sceneWarnings(s, 1).empty());
}


// ---- the README: a short guide whose scene and set-up lines stay true -------------------------------

std::string readme() { return slurp(std::string(SAWTOOTH_SOURCE_DIR) + "/README.md"); }

// The text of the fenced block that follows `marker` in the README (empty when there is none).
std::string blockAfter(const std::string& text, const std::string& marker, const std::string& fence) {
  const auto at = text.find(marker);
  if (at == std::string::npos) return {};
  const auto open = text.find(fence, at);
  if (open == std::string::npos) return {};
  const auto from = open + fence.size();
  const auto close = text.find("\n```", from);
  return close == std::string::npos ? std::string() : text.substr(from, close - from + 1);
}

TEST(Readme, TheFirstSceneIsTheSceneFileAndPassesCheckWithoutWarnings) {
  const std::string path = std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/first_scene.yaml";
  const std::string shown = blockAfter(readme(), "`scenes/first_scene.yaml`:", "```yaml\n");
  ASSERT_FALSE(shown.empty()) << "README.md shows no ```yaml block after `scenes/first_scene.yaml`:";
  EXPECT_EQ(shown, slurp(path)) << "the README's first scene differs from scenes/first_scene.yaml";
  const Outcome o = sawtooth("check '" + path + "'");
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(contains(o.out + o.err, "warning")) << o.out << o.err;
}

TEST(Readme, IsAGuideOfAtMost250LinesWithTheTwoSetUpCommandsAndExistingLinks) {
  const std::string text = readme();
  EXPECT_LE(std::count(text.begin(), text.end(), '\n'), 250);
  // .ci/run runs the line after each marker; both install as root from a fresh apt index.
  for (const std::string marker : {"# setup: install, build, run\n", "# setup: test\n"}) {
    const auto at = text.find(marker);
    ASSERT_NE(at, std::string::npos) << marker;
    const std::string install = "apt-get update && apt-get install -y ";
    EXPECT_EQ(text.compare(at + marker.size(), install.size(), install), 0) << marker;
  }
  // Every repository document the README names exists.
  for (std::size_t at = text.find("`docs/"); at != std::string::npos; at = text.find("`docs/", at + 1)) {
    const std::string name = text.substr(at + 1, text.find('`', at + 1) - at - 1);
    EXPECT_TRUE(std::filesystem::exists(std::string(SAWTOOTH_SOURCE_DIR) + "/" + name)) << name;
  }
}

// Two species of one density made q and dx_cm compare species 0 with species 1 as if they were heavy and light.
TEST(SceneWarnings, HeavyAndLightUndefinedIsAWarningThatQIsNaN) {
  Scene s = paperDefaultScene();
  s.species[1].density = s.species[0].density;
  auto w = sceneWarnings(s, 0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(contains(w[0], "q, q_exit and dx_cm are NaN")) << w[0];
  EXPECT_TRUE(contains(w[0], "species[0] (steel) and species[1] (plastic) have the same density, 7714 kg/m^3")) << w[0];
  s.species.pop_back();
  w = sceneWarnings(s, 0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(contains(w[0], "the scene has one species")) << w[0];
}

// `check` of a misspelt material listed plastc-plastc with steel's E' and passed.
TEST(Cli, CheckRefusesAMisspeltMaterialAtItsLine) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sawtooth_cli_plastc_" + std::to_string(getpid()) + ".yaml")).string();
  std::ofstream(path) << "name: plastc\nspecies:\n  - {name: steel, count: 150}\n  - {name: plastc, count: 150}\n";
  const Outcome o = sawtooth("check '" + path + "'");
  std::filesystem::remove(path);
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err.rfind("sawtooth check: error: " + path + ":4:5: species[1]: expected a known material", 0), 0u) << o.err;
  EXPECT_TRUE(contains(o.err, "did you mean 'plastic'?")) << o.err;
  EXPECT_FALSE(contains(o.out, "plastc-plastc")) << o.out;
}

// A run into the folder of the same run, completed, was told the folder "holds the outputs of another run".
TEST(RunFolder, TheSameCompletedRunSaysSoAndNamesExtend) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("sawtooth_cli_same_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  ASSERT_EQ(shortQuickstart(dir).code, 0);
  const Outcome again = shortQuickstart(dir);
  EXPECT_EQ(again.code, 2);
  EXPECT_TRUE(contains(again.err, "holds this run, completed")) << again.err;
  EXPECT_TRUE(contains(again.err, "--extend DURATION " + dir)) << again.err;
  EXPECT_FALSE(contains(again.err, "another run")) << again.err;
  const Outcome other = shortQuickstart(dir, "--set solver.seed=5");
  EXPECT_EQ(other.code, 2);
  EXPECT_TRUE(contains(other.err, "sawtooth run: error: " + dir + " holds the outputs of another run")) << other.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace saw
