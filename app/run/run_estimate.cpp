#include "app/run/run_estimate.h"

#include <algorithm>
#include <chrono>
#include "app/run/cpu_clock.h"
#include "sim/threading.h"
#include "sim/world.h"

namespace saw {

RunEstimate estimateRun(const Scene& scene, World& world, int probeSteps) {
  RunEstimate e;
  e.probeSteps = probeSteps;
  const double cpu0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  world.advanceSteps(probeSteps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = processCpuSeconds() - cpu0;
  e.secondsPerStep = wall / std::max(probeSteps, 1);
  e.steps = (scene.solver.settleTime + scene.solver.duration) / scene.solver.dt;
  e.beads = world.particles().size();
  // Below kMinBeadsPerThreadedLoop beads the step runs on one thread whatever solver.threads says.
  e.threads = static_cast<long>(e.beads) < kMinBeadsPerThreadedLoop ? 1 : scene.solver.threads;
  e.cpuShare = cpu / std::max(wall * e.threads, 1e-12);
  e.layered = layeredCell(scene);
  e.packedBedSlowdown = e.layered ? kLayeredBedSlowdown : kMonolayerBedSlowdown;
  return e;
}

}  // namespace saw
