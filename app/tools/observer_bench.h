// `sawtooth bench-observers`: what the observables cost on the bench scene (app/tools/bench_command.h):
// per call of a time step, of a whole sample (series.csv row), of its bed-state part
// (sim/bed_observables.h), of one coarse-grained field frame (sim/coarse_grain.h) and of encoding its
// files, as medians of interleaved rounds, and each observer's share of the steps between its calls.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runObserverBenchCommand(const std::vector<std::string>& args);

}  // namespace saw
