// What the sensitivity study costs: every child run's particle-steps ((settling + duration) / dt × beads)
// times the CPU time per particle-step that `sawtooth check`'s estimate measures (a timed burst of the
// first settling steps), taken once per figure scene on the baseline point's first run. A packed, shaken
// bed has more contacts per bead than that burst, so the true cost is higher; the report says so.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/studies/sensitivity_points.h"

namespace saw {

struct StudyRunCost {
  std::string point, stem, dir;
  bool done = false;
  double cpuSeconds = 0;
};

struct StudyEstimate {
  std::vector<StudyRunCost> runs;  // one-at-a-time pass first, then the crossed pass
  double cpuSeconds = 0, cpuSecondsToRun = 0;
  std::map<std::string, double> cpuPerParticleStep;  // by scene stem [s]
};

StudyEstimate estimateStudy(const std::vector<SensitivityPoint>& points);

}  // namespace saw
