#include "app/studies/validate_speed.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/interchange/liggghts_deck.h"
#include "app/report/report_provenance.h"
#include "app/run/initial_state.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/scene/enum_names.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_runner.h"
#include "app/studies/sweep_job_files.h"
#include "sim/world.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

// The sets of one size: the bench's cell (0.20 m high, 0.40 m above 2000 beads, unless the setup keeps the
// scene's height), a deck of `steps` steps.
std::vector<std::string> sizeSets(const SpeedSetup& su, int n) {
  std::vector<std::string> s = su.sets;
  s.push_back("species[0].count=" + std::to_string(n / 2));
  s.push_back("species[1].count=" + std::to_string(n - n / 2));
  if (!su.keepHeight) s.push_back(std::string("container.height=") + (n <= 2000 ? "0.20" : "0.40") + " m");
  s.push_back("solver.seed=1");
  return s;
}

double liggghtsRate(const std::string& dir, const std::string& launcher, long steps, const std::string& log) {
  const std::string cmd = "cd " + shellQuote(dir) + " && " + launcher + " -in " + kLiggghtsDeck + " -var nsteps " +
                          std::to_string(steps) + " -var ndump " + std::to_string(steps) + " -echo none -log " +
                          log + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return NAN;
  return liggghtsLoopRate(readFileOrEmpty(dir + "/" + log));
}

double sawtoothRate(const Scene& s, long steps) {
  std::unique_ptr<World> w = makeInitialWorld(s, [](LogLevel, std::string_view) {});
  const auto t0 = std::chrono::steady_clock::now();
  w->advanceSteps(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (w->aborted()) return NAN;
  return static_cast<double>(w->particles().size()) * static_cast<double>(steps) / wall;
}

nlohmann::json rowsJson(const std::vector<SpeedRow>& rows) {
  nlohmann::json a = nlohmann::json::array();
  for (const SpeedRow& r : rows)
    a.push_back({{"n", r.n}, {"sawtooth_1", r.sawtooth1}, {"sawtooth_2", r.sawtooth2}, {"liggghts_1", r.liggghts1},
                 {"liggghts_2", r.liggghts2}, {"sawtooth_2_wall_law", r.sawtooth2Law}});
  return a;
}

std::vector<double> numbers(const nlohmann::json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(x.is_number() ? x.get<double>() : NAN);
  return v;
}

}  // namespace

double liggghtsLoopRate(const std::string& text) {
  const std::size_t at = text.rfind("Loop time of ");
  if (at == std::string::npos) return NAN;
  double t = 0;
  int procs = 0;
  long steps = 0, atoms = 0;
  if (std::sscanf(text.c_str() + at, "Loop time of %lf on %d procs for %ld steps with %ld atoms", &t, &procs, &steps,
                  &atoms) != 4 || !(t > 0))
    return NAN;
  return static_cast<double>(atoms) * static_cast<double>(steps) / t;
}

std::vector<SpeedRow> measureSpeed(const SpeedSetup& su, std::string& measuredOn) {
  const std::string dir = su.outDir + "/speed";
  fs::create_directories(dir);
  // The cache key: everything that decides what is measured.
  nlohmann::json key = {{"scene", nlohmann::json::parse(resolvedSceneJson(readScene(su.scenePath, su.sets)))},
                        {"sizes", su.sizes}, {"steps", su.steps}, {"rounds", su.rounds},
                        {"liggghts", !su.liggghts.empty()}, {"mpirun", !su.mpirun.empty()}};
  const nlohmann::json cached = readJsonFileOrNull(dir + "/speed.json");
  if (cached.is_object() && cached.value("key", nlohmann::json()) == key) {
    std::vector<SpeedRow> rows;
    for (const auto& r : cached["rows"])
      rows.push_back({r["n"].get<int>(), numbers(r["sawtooth_1"]), numbers(r["sawtooth_2"]), numbers(r["liggghts_1"]),
                      numbers(r["liggghts_2"]), r["sawtooth_2_wall_law"].get<std::string>()});
    measuredOn = cached.value("measured", "");
    std::fprintf(stderr, "%s: speed: reusing %s/speed.json (%s)\n", su.command.c_str(), dir.c_str(), measuredOn.c_str());
    return rows;
  }
  if (su.cacheOnly) return {};
  // One export per size: the settled beads both codes start from.
  std::vector<SpeedRow> rows;
  std::vector<Scene> one, two;
  std::vector<ChildRun> exports;
  for (int n : su.sizes) {
    ChildRun c;
    c.dir = dir + "/N" + std::to_string(n);
    // This binary's running image, even if the file is rebuilt meanwhile (a fork keeps /proc/self/exe).
    c.program = "/proc/self/exe";
    c.args = {"export", "liggghts", su.scenePath, "--out", c.dir};
    for (const std::string& s : sizeSets(su, n)) c.args.insert(c.args.end(), {"--set", s});
    exports.push_back(c);
  }
  const RunnerResult ex = runChildren(exports, 1, "/proc/self/exe", stderr, su.command + " (speed exports)");
  if (ex.failed || ex.interrupted)
    throw std::runtime_error("speed: an export failed (" + dir + "/N*/log.txt)");
  for (int n : su.sizes) {
    const std::string d = dir + "/N" + std::to_string(n);
    std::vector<std::string> sets = sizeSets(su, n);
    sets.push_back("initial_state.file=" + fs::absolute(d).string() + "/" + kLiggghtsData);
    sets.push_back("initial_state.skip_settling=true");
    sets.push_back("initial_state.types=[steel, plastic]");
    sets.push_back("solver.threads=1");  // a scene of its own may ask for more
    one.push_back(readScene(su.scenePath, sets));
    SpeedRow r;
    r.n = n;
    sets.push_back("solver.threads=2");
    two.push_back(readScene(su.scenePath, sets));
    r.sawtooth2Law = nameOf(two.back().model.wallTangential);
    rows.push_back(r);
  }
  const std::string ranks2 = su.mpirun.empty() ? "" : su.mpirun + (geteuid() == 0 ? " --allow-run-as-root" : "") +
                                                         " -np 2 " + su.liggghts;
  for (int round = 1; round <= su.rounds; ++round) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      SpeedRow& r = rows[k];
      const std::string d = dir + "/N" + std::to_string(r.n), tag = std::to_string(round);
      r.liggghts1.push_back(su.liggghts.empty() ? NAN : liggghtsRate(d, su.liggghts, su.steps, "log.speed1." + tag));
      r.liggghts2.push_back(ranks2.empty() ? NAN : liggghtsRate(d, ranks2, su.steps, "log.speed2." + tag));
      r.sawtooth1.push_back(sawtoothRate(one[k], su.steps));
      r.sawtooth2.push_back(sawtoothRate(two[k], su.steps));
      std::fprintf(stderr, "%s: speed round %d, N = %d: LIGGGHTS %.2f / %.2f M, Sawtooth %.2f / %.2f M p-steps/s\n",
                   su.command.c_str(), round, r.n, r.liggghts1.back() / 1e6, r.liggghts2.back() / 1e6, r.sawtooth1.back() / 1e6,
                   r.sawtooth2.back() / 1e6);
    }
  }
  const std::string when = utcTimestampNow();
  double load[3] = {NAN, NAN, NAN};
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = NAN;
    std::fclose(f);
  }
  char tail[96];
  std::snprintf(tail, sizeof tail, ", load average %.1f over the last 5 minutes", load[1]);
  measuredOn = std::string(when) + ", commit " + buildCommitLabel() + (std::isfinite(load[0]) ? tail : "");
  nlohmann::json j = {{"key", key}, {"measured", measuredOn}, {"rows", rowsJson(rows)}};
  writeFileAtomic(dir + "/speed.json", j.dump(1) + "\n");
  return rows;
}

}  // namespace saw
