// `sawtooth bench --against liggghts`: the speed comparison with LIGGGHTS on the bench scene, made by the
// project itself. The bench scene (app/tools/bench_command.h) is written as a scene file, exported with
// `export liggghts` at each size (LIGGGHTS maps the paper's tangential laws to `tangential history`, the
// peer deck's model), and both codes step the same settled beads, interleaved round by round: LIGGGHTS on
// 1 and 2 MPI ranks, Sawtooth on 1 and 2 threads (app/studies/validate_speed.h does the measuring).
// Every round is printed, then the medians and the ratios Sawtooth / LIGGGHTS.
#pragma once

#include <string>
#include <vector>

#include "app/studies/validate_speed.h"

namespace saw {

struct BenchAgainstOptions {
  std::vector<int> sizes = {500, 1000, 2000, 4000};
  long steps = 5000;
  int rounds = 3;
  std::string outDir = "outputs/bench-liggghts";
  std::vector<std::string> sets;  // --set on top of the bench scene, for both codes
  bool json = false;
  std::string scene;              // a scene file to measure instead of the bench scene, in its own cell; its
                                  // bead counts are set per size (without sizesGiven: its own total)
  bool sizesGiven = true;
};

// Runs the comparison; progress lines go to stderr, the table (or JSON) to stdout. Returns the exit code.
int runBenchAgainstLiggghts(const BenchAgainstOptions& o);

// The table of every round and of the medians and ratios (what runBenchAgainstLiggghts prints).
std::string benchAgainstTable(const std::vector<SpeedRow>& rows, const BenchAgainstOptions& o,
                              const std::string& measuredOn);

}  // namespace saw
