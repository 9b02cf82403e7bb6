// How long a run of a scene will take, from a short timed burst of its own first steps (settling, with
// the scene's thread count, on this machine as loaded as it is now). `check` prints it with what it
// assumed; `sweep --slurm` sizes the job's --time from it.
#pragma once

#include <cstddef>

#include "sim/scene.h"

namespace saw {

class World;

// The burst's rate over the whole run's for the quickstart at the fast setting (dt 1e-5 s, E' capped at
// 2e7 Pa, 2 s): 300 beads in its monolayer, and 1360 beads (the same per unit width) in a 5 d gap.
constexpr double kMonolayerBedSlowdown = 1.4;
constexpr double kLayeredBedSlowdown = 1.9;

struct RunEstimate {
  int probeSteps = 0;          // steps timed
  double secondsPerStep = 0;   // wall
  double cpuShare = 1;         // process CPU time / (wall x threads) during the probe
  double steps = 0;            // (settle_time + duration) / dt
  int threads = 1;             // threads the step runs on (one below kMinBeadsPerThreadedLoop beads)
  std::size_t beads = 0;
  // A packed, shaken bed has more contacts per bead than the probe's beads falling from the lattice,
  // and a layered (3D) bed more than a monolayer: the burst's rate over a whole run's, measured on
  // scenes/quickstart.yaml at the fast setting (docs/PERFORMANCE.md, "What check assumes").
  double packedBedSlowdown = 1;
  bool layered = false;
  double solverSeconds() const { return steps * secondsPerStep * packedBedSlowdown; }
};

// Advances world by probeSteps steps (world is the scene's freshly built initial state).
RunEstimate estimateRun(const Scene& scene, World& world, int probeSteps = 300);

}  // namespace saw
