#include "app/scene/scene_warnings.h"

#include <thread>

namespace saw {

std::vector<std::string> sceneWarnings(const Scene& scene) {
  return sceneWarnings(scene, std::thread::hardware_concurrency());
}

std::vector<std::string> sceneWarnings(const Scene& scene, unsigned cores) {
  std::vector<std::string> out;
  // More threads than cores: the team's threads take turns on the cores, so the run is slower than
  // with one thread per core (results are the same for every thread count).
  if (cores > 0 && scene.solver.threads > static_cast<int>(cores))
    out.push_back("solver.threads = " + std::to_string(scene.solver.threads) + " is more than the " +
                  std::to_string(cores) + " cores of this machine: threads will share cores and the run will be "
                  "slower than with solver.threads = " + std::to_string(cores) +
                  " (the results do not depend on the thread count)");
  return out;
}

}  // namespace saw
