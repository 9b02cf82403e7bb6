// A short timed burst of real steps on a world: the rate `sawtooth check` and the sensitivity study's
// --dry-run base their run-time estimates on (the first steps of settling, on this machine as loaded as
// it is now).
#pragma once

#include "sim/world.h"

namespace saw {

struct StepTiming {
  int steps = 0;
  double wallPerStep = 0;  // [s]
  double cpuPerStep = 0;   // [s] process CPU time
};

// Advance the world by steps steps and time them.
StepTiming timeStepBurst(World& world, int steps);

}  // namespace saw
