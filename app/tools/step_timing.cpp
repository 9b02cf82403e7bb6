#include "app/tools/step_timing.h"

#include <chrono>
#include <ctime>

namespace saw {

StepTiming timeStepBurst(World& world, int steps) {
  timespec c0{}, c1{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
  const auto t0 = std::chrono::steady_clock::now();
  world.advanceSteps(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
  const double cpu = (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
  StepTiming t;
  t.steps = steps;
  t.wallPerStep = wall / steps;
  t.cpuPerStep = cpu / steps;
  return t;
}

}  // namespace saw
