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

}  // namespace

int runCheckCommand(const std::vector<std::string>& raw) {
  CliArgs args;
  try {
    args = parseCliArgs(raw, {"--set"}, {});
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
