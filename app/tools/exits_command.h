// `sawtooth exits`: the exit streams of continuous separation (Fig. 8) from the exits.csv of a run's
// seeds (app/run/exit_log_observer.h): the exit rate and the purity of each gate's stream against time,
// for all beads and for the inlet-born ones alone (which the state before the gates opened cannot bias),
// the residence-time distribution per species, and over a steady window the rates, purities, q of the
// exit streams and residence times as mean +- SE over the runs (docs/CONTINUOUS.md).
#pragma once

#include <string>
#include <vector>

namespace saw {

int runExitsCommand(const std::vector<std::string>& args);

}  // namespace saw
