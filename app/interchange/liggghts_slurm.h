// A Slurm job for the LIGGGHTS run of an export (`sawtooth export liggghts ... --slurm FILE --ranks N`):
// N MPI ranks in one job, absolute paths, a time limit estimated from the run's particle-steps, so that
// a scene that outgrows one machine runs on a cluster with the script as written.
#pragma once

#include <cstddef>
#include <string>

namespace saw {

struct LiggghtsSlurmJob {
  std::string exportDir;   // the export's folder, absolute
  std::string importHint;  // the `sawtooth import liggghts ...` line to run afterwards
  int ranks = 2;
  long steps = 0;          // the deck's nsteps
  std::size_t beads = 0;
  std::string time;        // --time; empty: liggghtsSlurmTime
};

// LIGGGHTS' particle-steps per second and rank that the time estimate assumes: a quarter of the 7-8 M
// one rank does at N = 500 ... 4000 on the development machine (docs/PERFORMANCE.md), for the larger,
// communication-bound runs a cluster job is for; the estimate then takes kSlurmTimeMargin (3×) on top.
constexpr double kLiggghtsRankRate = 2e6;

// "[D-]HH:MM:SS": steps × beads / (ranks × kLiggghtsRankRate) × 3, at least 10 minutes.
std::string liggghtsSlurmTime(long steps, std::size_t beads, int ranks);

// The job script. Throws std::invalid_argument for an export folder Slurm cannot name (a double quote
// or line break in its path).
std::string liggghtsSlurmScript(const LiggghtsSlurmJob& job);

}  // namespace saw
