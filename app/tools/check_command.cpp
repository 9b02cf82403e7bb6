// `sawtooth check SCENE.yaml [--set k=v]...`: validate the scene and print what a run would face:
// contact times and steps per collision per pair, Gamma, bead count, warnings and an estimated run time
// with what the estimate assumed.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/run/run_command.h"
#include "app/run/run_estimate.h"
#include "app/run/run_report.h"
#include "app/scene/scene_limits.h"
#include "app/scene/scene_reader.h"
#include "app/scene/scene_warnings.h"
#include "app/cli/usage_error.h"
#include "app/report/number_format.h"
#include "app/run/provenance.h"
#include "app/studies/tradeoff_observables.h"
#include "sim/contact_law_table.h"
#include "sim/sim_error.h"
#include "sim/threading.h"
#include "sim/world.h"

namespace saw {
namespace {

// Prints the estimate from a short timed burst of real steps and what it assumed, so that a miss can
// be read.
void printRunEstimate(const Scene& scene, World& world) {
  const RunEstimate e = estimateRun(scene, world);
  const double sec = e.secondsPerStep, steps = e.steps, share = e.cpuShare;
  const int probe = e.probeSteps, threads = e.threads;
  const unsigned cores = std::thread::hardware_concurrency();
  std::printf("estimated solver time: %.3g s (%.3g steps at %.3g ms per step in a packed bed, rendering extra)\n",
              e.solverSeconds(), steps, 1e3 * sec * e.packedBedSlowdown);
  // The rate, where it was measured, and how much of the threads' time the process actually ran.
  const std::size_t beads = e.beads;
  const std::string serialNote = " (serial below " + std::to_string(kMinBeadsPerThreadedLoop) + " beads)";
  std::printf("  assumed: the wall-clock rate of %d steps timed just now, the first steps of settling (beads "
              "falling from the lattice): %.3g M particle-steps/s with %zu beads on %d thread(s)%s, %u core(s) "
              "on this machine\n",
              probe, beads / std::max(sec, 1e-12) / 1e6, beads, threads,
              threads < scene.solver.threads ? serialNote.c_str() : "", cores);
  if (share < 0.8)
    std::printf("  the machine was busy: the process ran only %.0f %% of that time on its %d thread(s), so an "
                "idle machine runs faster than estimated\n",
                100 * share, threads);
  std::printf("  a packed, shaken %s has more contacts per bead than this burst: %.1fx its time per step, as "
              "measured on the quickstart (a monolayer %.1fx, a layered cell %.1fx)\n",
              e.layered ? "layered (3D) bed" : "monolayer", e.packedBedSlowdown, kMonolayerBedSlowdown,
              kLayeredBedSlowdown);
  std::printf("  other work on this machine takes cores from the run and makes it slower than estimated\n");
}

// --tolerance NAME=VALUE: the cheapest setting of the observable trade-off study (docs/TRADEOFF.md) whose
// difference from the real-moduli reference lies within VALUE for the scene's nearest study scene, from
// the study's evidence file. Throws UsageError when the evidence or a tolerance cannot be read.
void printRecommendations(const Scene& scene, const std::vector<std::string>& tolerances, const std::string& evidencePath,
                          const std::string& ownSetting) {
  const std::string text = readFileOrEmpty(evidencePath);
  if (text.empty())
    throw UsageError("--evidence: cannot read " + evidencePath +
                     " (the trade-off study's evidence file, written by `sawtooth tradeoff observables`)");
  ObservablesResults results;
  std::string made, composed = "unknown";
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    results = resultsFromEvidence(j);
    if (j.contains("provenance") && j["provenance"].contains("run_commits"))
      for (const auto& [commit, n] : j["provenance"]["run_commits"].items())
        made += (made.empty() ? "" : ", ") + commit + " (" + std::to_string(n.get<int>()) + " runs)";
    if (j.contains("provenance") && j["provenance"].contains("composed_at") && j["provenance"]["composed_at"].is_string())
      composed = j["provenance"]["composed_at"].get<std::string>();
  } catch (const std::exception& e) {
    throw UsageError(evidencePath + ": " + e.what());
  }
  const ObservablesPlan& plan = observablesPlan();
  const std::string nearest = nearestObservableScene(scene);
  std::vector<std::pair<std::string, double>> asked;
  for (const std::string& t : tolerances) {
    const std::size_t eq = t.find('=');
    char* end = nullptr;
    const double tol = eq == std::string::npos ? 0 : std::strtod(t.c_str() + eq + 1, &end);
    if (eq == std::string::npos || end == t.c_str() + eq + 1 || *end != '\0' || !(tol > 0))
      throw UsageError("--tolerance expects NAME=VALUE with a positive number (q=2, t90=0.5, dx=1), found '" + t + "'");
    asked.emplace_back(t.substr(0, eq), tol);
  }
  // Every name is checked before anything is printed.
  std::vector<const ObservableStatistic*> statistics;
  for (const auto& [name, tol] : asked) {
    statistics.push_back(statisticFor(plan, nearest, name));
    if (!statistics.back()) {
      std::string have;
      for (const ObservableScene& s : plan.scenes)
        if (s.name == nearest)
          for (const ObservableStatistic& x : s.statistics)
            have += (have.empty() ? "" : ", ") +
                    (x.name.ends_with("_" + nearest) ? x.name.substr(0, x.name.size() - nearest.size() - 1) : x.name);
      throw UsageError("--tolerance " + name + ": the study measures no '" + name + "' for a " + nearest +
                       " scene (it measures " + have + ")");
    }
  }
  std::printf("setting for a tolerance (the trade-off study's '%s' scene stands for this one; evidence %s, composed "
              "at commit %s from runs of commit %s):\n",
              nearest.c_str(), evidencePath.c_str(), composed.c_str(), made.empty() ? "unknown" : made.c_str());
  std::printf("  this scene runs at: %s\n",
              ownSetting.empty() ? "none of the study's settings (its integrator, dt or stiffness cap differ)"
                                 : ("the study's '" + ownSetting + "'").c_str());
  for (std::size_t k = 0; k < asked.size(); ++k) {
    const double tol = asked[k].second;
    const ObservableStatistic* st = statistics[k];
    const std::string best = cheapestWithin(plan, results, st->name, tol);
    if (best.empty()) {
      std::printf("  %s within %g %s: no setting is shown to meet it by the recorded seeds\n", st->label.c_str(), tol,
                  st->unit.c_str());
      continue;
    }
    std::string label, sets;
    for (const NumericalSetting& s : plan.settings)
      if (s.name == best) {
        label = s.label;
        for (const std::string& x : s.sets) sets += " --set '" + x + "'";
      }
    const StatisticResult* r = results.find(st->name, best);
    const std::string evidence =
        best == plan.reference().name
            ? std::string("the reference itself: no cheaper setting is shown within it")
            : "difference from the reference " + formatNumber(r->difference.value, withSign(significantDigits(3))) +
                  " " + st->unit + ", 90 % interval " + formatInterval(r->interval, significantDigits(3));
    std::printf("  %s within %g %s: %s (%s); %s;%s\n", st->label.c_str(), tol, st->unit.c_str(), best.c_str(),
                label.c_str(), evidence.c_str(), sets.c_str());
  }
}

}  // namespace

int runCheckCommand(const std::vector<std::string>& raw) {
  CliArgs args;
  try {
    args = parseCliArgs(raw, {"--set", "--tolerance", "--evidence"}, {});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (args.positional.size() != 1)
    throw UsageError("expected one scene file, found " + std::to_string(args.positional.size()) + " arguments");
  Scene scene;
  try {
    scene = readScene(args.positional[0], args.all("--set"));
  } catch (const SceneLimitError& e) {
    // Every value is valid on its own; the run they add up to is refused.
    std::printf("verdict: REFUSED: %s\n", e.what());
    return kExitBadInput;
  }
  std::optional<World> built;
  try {
    built.emplace(scene, InitialFill::RandomLattice);
  } catch (const SimError& e) {
    throw SimError(args.positional[0] + ": " + e.what());  // the solver does not know the file name
  }
  World& world = *built;
  std::printf("%s", describeDerived(scene, world).c_str());
  std::printf("contact laws: %s\n", describeLaws(scene.model).c_str());
  for (const std::string& w : sceneWarnings(scene)) std::printf("warning: %s\n", w.c_str());
  printRunEstimate(scene, world);
  if (const std::vector<std::string> tolerances = args.all("--tolerance"); !tolerances.empty())
    printRecommendations(scene, tolerances,
                         args.value("--evidence", sourceTreeFile("docs/tradeoff/observables/evidence.json")),
                         settingOfScene(args.positional[0], args.all("--set"), scene));
  const StabilityReport& st = world.stability();
  if (st.refuse() && !scene.solver.allowUnresolved) {
    std::printf("verdict: REFUSED: %s\n", st.describeWorst(scene.solver.dt).c_str());
    return kExitBadInput;  // a scene run would refuse is bad input
  }
  std::printf("verdict: %s\n", st.warn() ? ("runs, with a warning: " + st.describeWorst(scene.solver.dt)).c_str()
                                         : "ok (>= 20 steps per collision for every contact type)");
  return kExitOk;
}

}  // namespace saw
