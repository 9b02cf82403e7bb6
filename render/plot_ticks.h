// The tick marks of a linear plot axis, chosen and labelled here rather than by PLplot, so that the
// layout knows every tick label's text (and so its width) before anything is drawn: the y-axis label
// is placed clear of the widest tick label, and a layout test can check that no two texts overlap.
#pragma once

#include <string>
#include <vector>

namespace saw {

struct AxisTicks {
  double step = 1;                  // distance between major ticks (1, 2 or 5 x 10^k)
  std::vector<double> values;       // the ticks inside [lo, hi], ascending
  std::vector<std::string> labels;  // their labels: as many decimals as the step needs, U+2212 minus
};

// Ticks for an axis spanning [lo, hi] (lo < hi): the 1-2-5 step that gives 4 to about 8 ticks.
AxisTicks axisTicks(double lo, double hi);

}  // namespace saw
