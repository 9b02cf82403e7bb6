// How long a run of a scene will take, from a short timed burst of its own first steps (settling, with
// the scene's thread count, on this machine as loaded as it is now). `check` prints it with what it
// assumed; `sweep --slurm` sizes the job's --time from it.
#pragma once

#include <cstddef>

#include "sim/scene.h"

namespace saw {

class World;

struct RunEstimate {
  int probeSteps = 0;          // steps timed
  double secondsPerStep = 0;   // wall
  double cpuShare = 1;         // process CPU time / (wall x threads) during the probe
  double steps = 0;            // (settle_time + duration) / dt
  int threads = 1;             // threads the step runs on (one below kMinBeadsPerThreadedLoop beads)
  std::size_t beads = 0;
  double solverSeconds() const { return steps * secondsPerStep; }
};

// Advances world by probeSteps steps (world is the scene's freshly built initial state).
RunEstimate estimateRun(const Scene& scene, World& world, int probeSteps = 300);

}  // namespace saw
