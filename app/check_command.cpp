// `sawtooth check SCENE.yaml [--set k=v]...`: validate the scene and print what a run would face:
// contact times and steps per collision per pair, Gamma, bead count and an estimated run time.
#include <chrono>
#include <cstdio>

#include "app/cli_args.h"
#include "app/run_command.h"
#include "app/run_report.h"
#include "app/scene_error.h"
#include "app/scene_limits.h"
#include "app/scene_reader.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace saw {

int runCheckCommand(const std::vector<std::string>& raw) {
  CliArgs args;
  try {
    args = parseCliArgs(raw, {"--set"}, {});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sawtooth check: %s\nusage: sawtooth check SCENE.yaml [--set key=value]...\n", e.what());
    return 2;
  }
  if (args.positional.size() != 1) {
    std::fprintf(stderr, "usage: sawtooth check SCENE.yaml [--set key=value]...\n");
    return 2;
  }
  try {
    const Scene scene = readScene(args.positional[0], args.all("--set"));
    World world(scene, InitialFill::RandomLattice);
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
      return 2;
    }
    std::printf("verdict: %s\n", st.warn() ? ("runs, with a warning: " + st.describeWorst(scene.solver.dt)).c_str()
                                           : "ok (>= 20 steps per collision for every contact type)");
    return 0;
  } catch (const SceneLimitError& e) {
    // Every value is valid on its own; the run they add up to is refused.
    std::printf("verdict: REFUSED: %s\n", e.what());
    return 2;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const SimError& e) {
    std::fprintf(stderr, "error: %s: %s\n", args.positional[0].c_str(), e.what());
    return 2;
  }
}

}  // namespace saw
