#include "app/scene/interval_times.h"

#include <algorithm>
#include <cmath>

namespace saw {

long intervalTimesCount(Real duration, Real every) {
  constexpr Real kTolerance = 1e-9;
  constexpr Real kCap = 1e15;  // far above any accepted count; keeps the conversion to long defined
  return static_cast<long>(std::min(std::floor(duration / every + kTolerance), kCap)) + 1;
}

}  // namespace saw
