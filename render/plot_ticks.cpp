#include "render/plot_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace saw {

AxisTicks axisTicks(double lo, double hi) {
  AxisTicks t;
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return t;
  // The smallest 1-2-5 step that gives at most 8 intervals across the span.
  const double raw = span / 8;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * decade;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw * (1 - 1e-9)) {
      step = m * decade;
      break;
    }
  t.step = step;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int k = 0;; ++k) {
    double v = first + k * step;
    if (v > hi + 1e-9 * span) break;
    if (std::abs(v) < 1e-9 * step) v = 0;  // no "-0"
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v));
    t.values.push_back(v);
    t.labels.push_back((v < 0 ? "−" : "") + std::string(buf));
  }
  return t;
}

}  // namespace saw
