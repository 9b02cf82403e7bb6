#include "app/run/run_estimate.h"

#include <algorithm>
#include <chrono>
#include <ctime>

#include "sim/threading.h"
#include "sim/world.h"

namespace saw {

RunEstimate estimateRun(const Scene& scene, World& world, int probeSteps) {
  RunEstimate e;
  e.probeSteps = probeSteps;
  timespec c0{}, c1{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
  const auto t0 = std::chrono::steady_clock::now();
  world.advanceSteps(probeSteps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
  const double cpu = (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
  e.secondsPerStep = wall / std::max(probeSteps, 1);
  e.steps = (scene.solver.settleTime + scene.solver.duration) / scene.solver.dt;
  e.beads = world.particles().size();
  // Below kMinBeadsPerThreadedLoop beads the step runs on one thread whatever solver.threads says.
  e.threads = static_cast<long>(e.beads) < kMinBeadsPerThreadedLoop ? 1 : scene.solver.threads;
  e.cpuShare = cpu / std::max(wall * e.threads, 1e-12);
  return e;
}

}  // namespace saw
