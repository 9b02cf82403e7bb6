// The process's CPU time: rates that other work on a shared machine should not change (bench, check's
// estimate, the trade-off study's costs). A single-threaded solver's CPU time still shares the caches
// and memory bandwidth with that work, but not the cores' time slices.
#pragma once

#include <ctime>

namespace saw {

inline double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace saw
