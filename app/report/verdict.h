// The outcome of a claim's rule: its words are in the enum-name table (app/scene/enum_names.h), so the
// reports, their JSON twins and the sensitivity records spell a verdict one way.
#pragma once

namespace saw {

enum class Verdict {
  agrees,        // the confidence interval lies inside the claim's region
  disagrees,     // the interval lies wholly outside it
  inconclusive,  // the interval straddles a bound of the region
  not_measured,  // no interval: the runs are missing or too few
};

}  // namespace saw
