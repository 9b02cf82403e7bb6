// Times at a fixed interval from 0 to a duration: the schedule of output.snapshots "every T" and of
// the trajectory frames. A pure function, so that the scene reader (and its fuzzer) can count the
// times without the run's machinery.
#pragma once

#include "sim/real.h"

namespace saw {

// The number of times 0, every, 2 every, ... <= duration, counting k every <= duration within 1e-9
// every (so "every 0.01 s" over 5 s ends at 5 s although 5 / 0.01 < 500 in doubles); at most 1e15 + 1.
long intervalTimesCount(Real duration, Real every);

}  // namespace saw
