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

// Whether a claim at a point of a study could be judged: its runs are all finished, some are missing, or
// the point cannot run (the scene reader refuses its overrides). Only complete runs have a Verdict.
enum class ClaimRuns { complete, missing, not_run };

}  // namespace saw
