// `sawtooth check SCENE.yaml [--set k=v]...`: validate the scene and print what a run would face:
// contact times and steps per collision per pair, Gamma, bead count and an estimated run time.
#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "app/cli_args.h"
#include "app/run_command.h"
#include "app/run_report.h"
#include "app/scene_reader.h"
#include "app/usage_error.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace saw {

int runCheckCommand(const std::vector<std::string>& raw) {
  constexpr const char* kUsage = "sawtooth check SCENE.yaml [--set key=value]...";
  CliArgs args;
  try {
    args = parseCliArgs(raw, {"--set"}, {});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what(), kUsage);
  }
  if (args.positional.size() != 1) throw UsageError("expected one scene file", kUsage);
  const Scene scene = readScene(args.positional[0], args.all("--set"));
  std::optional<World> built;
  try {
    built.emplace(scene, InitialFill::RandomLattice);
  } catch (const SimError& e) {
    throw SimError(args.positional[0] + ": " + e.what());  // the solver does not know the file name
  }
  World& world = *built;
  std::printf("%s", describeDerived(scene, world).c_str());
  // Estimate the cost from a short timed burst of real steps on this scene.
  const int probe = 300;
  const auto t0 = std::chrono::steady_clock::now();
  world.advanceSteps(probe);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / probe;
  const double steps = (scene.solver.settleTime + scene.solver.duration) / scene.solver.dt;
  std::printf("estimated solver time: %.3g s (%.3g steps at %.3g ms per step, rendering extra)\n", steps * sec,
              steps, 1e3 * sec);
  const StabilityReport& st = world.stability();
  if (st.refuse() && !scene.solver.allowUnresolved) {
    std::printf("verdict: REFUSED: %s\n", st.describeWorst(scene.solver.dt).c_str());
    return 2;  // a scene run would refuse is bad input
  }
  std::printf("verdict: %s\n", st.warn() ? ("runs, with a warning: " + st.describeWorst(scene.solver.dt)).c_str()
                                         : "ok (>= 20 steps per collision for every contact type)");
  return 0;
}

}  // namespace saw
