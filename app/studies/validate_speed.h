// Speed on the matched scene: Sawtooth against LIGGGHTS `hertz tangential history` on the same settled
// beads, N = 500 ... 4000, one core (1 thread, 1 rank) and two (2 threads, 2 MPI ranks), interleaved round
// by round (LIGGGHTS 1, LIGGGHTS 2, Sawtooth 1, Sawtooth 2 for each N), so both codes see the same state
// of a shared host. LIGGGHTS' rate is from its "Loop time" line (set-up excluded), Sawtooth's from the
// wall time of World::advanceSteps over the same steps from the same state. Cached in OUT/speed/speed.json
// and reused while the scene, sizes, steps and rounds are the same.
#pragma once

#include <string>
#include <vector>

namespace saw {

struct SpeedRow {
  int n = 0;
  // Particle-steps per wall second, one per round; NaN where a measurement failed or was not possible.
  std::vector<double> sawtooth1, sawtooth2, liggghts1, liggghts2;
  std::string sawtooth2Law;  // the wall law of the two-thread Sawtooth runs ("mindlin" or "kondic")
};

struct SpeedSetup {
  std::string scenePath, outDir;          // outDir: the study folder
  std::vector<std::string> sets;          // on top of the matched scene
  std::vector<int> sizes = {500, 1000, 2000, 4000};
  long steps = 5000;
  int rounds = 3;
  std::string liggghts, mpirun;           // absolute paths; empty: that column is not measured
  bool cacheOnly = false;                 // read the cache, measure nothing (no cache: no rows)
  std::string command = "validate";      // the command its progress lines on stderr are labelled with
  bool keepHeight = false;                // true: the scene's own cell height at every size (a user's scene)
};

// Measures (or reads the cache). Progress lines go to stderr.
std::vector<SpeedRow> measureSpeed(const SpeedSetup& setup, std::string& measuredOn);

// LIGGGHTS' "Loop time of T on P procs for S steps with N atoms" from a log: N * S / T, or NaN.
double liggghtsLoopRate(const std::string& logText);

}  // namespace saw
