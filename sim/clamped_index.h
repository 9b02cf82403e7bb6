// The index of a bin from a coordinate in bin widths, clamped to [0, n - 1] before the conversion to int:
// a centre that escaped the grid, or one that is not finite in the step before the monitors stop the run,
// never indexes out of range, and never converts an out-of-range double (undefined behaviour). For every
// finite value it equals std::clamp(static_cast<int>(v), 0, n - 1), so the bins of a run do not change.
#pragma once

#include <algorithm>

#include "sim/real.h"

namespace saw {

inline int clampedIndex(Real v, int n) {
  // std::max(0, NaN) is 0: a NaN coordinate lands in the first bin.
  return static_cast<int>(std::min(std::max(Real(0), v), static_cast<Real>(n - 1)));
}

}  // namespace saw
