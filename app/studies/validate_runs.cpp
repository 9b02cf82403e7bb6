#include "app/studies/validate_runs.h"
#include "app/cli/text_format.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/interchange/liggghts_deck.h"
#include "app/interchange/liggghts_export_command.h"
#include "app/interchange/liggghts_import.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/scene/scene_reader.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

std::string seconds(double t) { return printfNumber("%gs", t); }

std::vector<std::string> setArgs(const std::vector<std::string>& sets) {
  std::vector<std::string> a;
  for (const std::string& s : sets) a.insert(a.end(), {"--set", s});
  return a;
}

// The species names in scene order, as initial_state.types wants them.
std::string typesList(const Scene& s) {
  std::string t = "[";
  for (std::size_t i = 0; i < s.species.size(); ++i) t += (i ? ", " : "") + s.species[i].name;
  return t + "]";
}

ChildRun liggghtsChild(const std::string& scenePath, const ValidationUnit& u, const std::string& liggghts) {
  ChildRun c;
  c.dir = u.exportDir();
  c.program = liggghts;
  c.workDir = u.exportDir();
  c.args = {"-in", kLiggghtsDeck, "-log", "log.liggghts", "-echo", "none"};
  const Scene s = readScene(scenePath, u.sets);
  c.expectedHash = sceneHashHex(resolvedSceneJson(s));
  int beads = 0;
  for (const Species& sp : s.species) beads += sp.count;
  c.cost = 3 * s.solver.duration * beads;  // LIGGGHTS takes ~3x Sawtooth's time per step (docs/PERFORMANCE.md)
  c.beads = static_cast<std::size_t>(beads);
  return c;
}

long exportedSteps(const ValidationUnit& u) {
  const nlohmann::json j = readJsonFileOrNull(u.exportDir() + "/" + kLiggghtsExportJson);
  return j.is_object() && j.contains("steps") && j["steps"].is_number() ? j["steps"].get<long>() : -1;
}

std::vector<fs::path> dumpsIn(const std::string& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().filename().string().rfind("dump.", 0) == 0) out.push_back(e.path());
  return out;
}

long dumpStep(const fs::path& p) { return std::atol(p.filename().string().c_str() + 5); }

}  // namespace

std::vector<ValidationCase> validationCases(double duration) {
  const std::string T = seconds(duration), d = "solver.duration=" + std::to_string(duration) + " s";
  return {
      // From the unsettled lattice (no settling before the export), 1 s with the drive off: the fall of
      // ~15 cm takes ~0.2 s, the bed is at rest well before 1 s.
      {"bed", "settled bed", {"drive.amplitude=0", "solver.settle_time=0", "solver.duration=1 s"}, true},
      {"horizontal_k0_" + T, "horizontal, κ = 0", {"drive.direction=horizontal", "container.asymmetry=0", d}, false},
      {"horizontal_k0.5_" + T, "horizontal, κ = 0.5", {"drive.direction=horizontal", "container.asymmetry=0.5", d}, false},
      {"vertical_k0_" + T, "vertical, κ = 0", {"drive.direction=vertical", "container.asymmetry=0", d}, false},
      {"vertical_k0.5_" + T, "vertical, κ = 0.5", {"drive.direction=vertical", "container.asymmetry=0.5", d}, false},
  };
}

const std::vector<std::string>& paperLawSets() {
  static const std::vector<std::string> s = {"model.tangential=haff_werner", "model.wall_tangential=kondic",
                                             "model.rolling=none"};
  return s;
}

std::vector<std::string> ValidationUnit::sawtoothSets(bool paper) const {
  std::vector<std::string> s = sets;
  s.push_back("initial_state.file=" + exportDir() + "/" + kLiggghtsData);
  s.push_back("initial_state.skip_settling=true");
  if (paper) s.insert(s.end(), paperLawSets().begin(), paperLawSets().end());
  return s;
}

std::vector<ValidationUnit> validationUnits(const std::vector<ValidationCase>& cases, int seeds,
                                            const std::string& outDir, const std::vector<std::string>& extraSets) {
  std::vector<ValidationUnit> out;
  const std::string root = fs::absolute(outDir).lexically_normal().string();
  // Seed after seed, so that a study stopped part-way has every case with fewer seeds.
  for (int k = 1; k <= seeds; ++k)
    for (const ValidationCase& c : cases) {
      ValidationUnit u;
      u.vcase = &c;
      u.seed = k;
      u.dir = root + "/" + c.name + "/seed" + std::to_string(k);
      u.sets = c.sets;
      u.sets.push_back("solver.seed=" + std::to_string(k));
      u.sets.insert(u.sets.end(), extraSets.begin(), extraSets.end());
      out.push_back(std::move(u));
    }
  return out;
}

bool exportIsCurrent(const std::string& scenePath, const ValidationUnit& unit) {
  const std::string dir = unit.exportDir();
  if (!fs::exists(dir + "/" + kLiggghtsDeck) || !fs::exists(dir + "/" + kLiggghtsData)) return false;
  const nlohmann::json j = readJsonFileOrNull(dir + "/" + kLiggghtsExportJson);
  if (!j.is_object() || !j.contains("scene")) return false;
  return j["scene"] == nlohmann::json::parse(resolvedSceneJson(readScene(scenePath, unit.sets)));
}

std::vector<ChildRun> exportChildren(const std::string& scenePath, const std::vector<ValidationUnit>& units) {
  std::vector<ChildRun> out;
  for (const ValidationUnit& u : units) {
    if (exportIsCurrent(scenePath, u)) continue;
    ChildRun c;
    c.dir = u.exportDir();
    // This binary's running image, even if the file is rebuilt meanwhile (a fork keeps /proc/self/exe).
    c.program = "/proc/self/exe";
    c.args = {"export", "liggghts", scenePath, "--out", u.exportDir()};
    for (const std::string& a : setArgs(u.sets)) c.args.push_back(a);
    c.cost = 1;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<ChildRun> runChildrenOf(const std::string& scenePath, const std::vector<ValidationUnit>& units,
                                    const std::string& liggghts) {
  std::vector<ChildRun> out;
  for (const ValidationUnit& u : units) {
    if (!exportIsCurrent(scenePath, u)) continue;
    if (!liggghts.empty()) {
      ChildRun c = liggghtsChild(scenePath, u, liggghts);
      if (!runIsDone(c)) {
        for (const fs::path& p : dumpsIn(u.exportDir())) fs::remove(p);
        out.push_back(std::move(c));
      }
    }
    for (int paper = 0; paper <= (u.vcase->bed ? 0 : 1); ++paper) {
      ChildRun c;
      c.dir = paper ? u.paperDir() : u.sawtoothDir();
      std::vector<std::string> sets = u.sawtoothSets(paper);
      const Scene probe = readScene(scenePath, sets);
      sets.push_back("initial_state.types=" + typesList(probe));
      Scene s = readScene(scenePath, sets);
      s.output.render = false;
      c.expectedHash = sceneHashHex(resolvedSceneJson(s));
      c.args = {"run", scenePath, "--out", c.dir, "--continue"};
      for (const std::string& a : setArgs(sets)) c.args.push_back(a);
      c.args.insert(c.args.end(), {"--no-render", "--log", c.dir + "/log.txt", "--quiet"});
      int beads = 0;
      for (const Species& sp : s.species) beads += sp.count;
      c.cost = s.solver.duration * beads;
      c.duration = s.solver.duration;
      c.steps = s.solver.duration / s.solver.dt;
      c.beads = static_cast<std::size_t>(beads);
      c.threads = s.solver.threads;
      out.push_back(std::move(c));
    }
  }
  return out;
}

int importFinishedLiggghts(const std::string& scenePath, const std::vector<ValidationUnit>& units) {
  int n = 0;
  for (const ValidationUnit& u : units) {
    if (!exportIsCurrent(scenePath, u)) continue;
    if (runIsDone(liggghtsChild(scenePath, u, ""))) continue;
    const long steps = exportedSteps(u);
    const std::string last = u.exportDir() + "/dump." + std::to_string(steps) + ".liggghts";
    if (steps < 0 || !fs::exists(last)) continue;
    std::vector<std::string> args = {"liggghts", u.exportDir(), "--scene", scenePath, "--out", u.exportDir()};
    for (const std::string& a : setArgs(u.sets)) args.push_back(a);
    std::fflush(stdout);
    if (runImportCommand(args) != 0) continue;
    ++n;
    // series.csv holds every frame now: the first and the last dump are enough (the state and the bed).
    for (const fs::path& p : dumpsIn(u.exportDir()))
      if (dumpStep(p) != 0 && dumpStep(p) != steps) fs::remove(p);
  }
  return n;
}

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t from = 0;
  while (from <= p.size()) {
    const std::size_t to = p.find(':', from);
    const std::string dir = p.substr(from, to == std::string::npos ? std::string::npos : to - from);
    const std::string cand = (dir.empty() ? "." : dir) + "/" + program;
    if (access(cand.c_str(), X_OK) == 0) return fs::absolute(cand).string();
    if (to == std::string::npos) break;
    from = to + 1;
  }
  return "";
}

}  // namespace saw
