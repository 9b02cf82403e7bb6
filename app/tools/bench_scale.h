// `sawtooth bench --scale`: time per particle-step and memory per bead from N = 10^3 to 10^6 beads. The
// bench scene's cell (app/tools/bench_command.h) is made wider with N, 10 teeth (43 cm) per 2000 beads at
// its 20 cm height, so the bed keeps its depth and every size measures the same physics per bead. Each size
// starts from the lattice fill, falls for `warmup` simulated seconds (long enough for the lattice rows to
// close their 0.1 d gaps and collide, so contacts are being made and broken), then `steps` steps are timed.
// Memory per bead is the growth of the process's resident set while the world is built and warmed up,
// divided by N (the allocator's free pages returned first; small N is dominated by fixed costs).
#pragma once

#include <string>
#include <vector>

namespace saw {

struct BenchScaleOptions {
  std::vector<int> sizes = {1000, 10000, 100000, 1000000};
  long steps = 200;
  double warmup = 0.02;  // simulated seconds of falling before the timed steps
  int threads = 1;
  bool json = false;
  // > 0: a layered (3D) box of this gap [m], its beads per 10 teeth grown with the gap (2000 x G / 6.6 mm),
  // so the bed keeps the bench cell's depth; 0: the bench cell's monolayer.
  double gap = 0;
};

struct BenchScaleRow {
  int n = 0, teeth = 0;
  double lengthMetres = 0;
  double setupSeconds = 0;          // building the world (fill, neighbour list) and the warm-up
  double nanosecondsPerParticleStep = 0;
  double bytesPerBead = 0;          // resident-set growth / N
  double maxOverlapOverD = 0;       // the largest overlap so far: > 0 once the rows collide
  std::string abortReason;          // the run stopped: its numbers mean nothing
};

// Measures one size.
BenchScaleRow measureScale(int n, const BenchScaleOptions& o);

// Runs every size, prints the table (or JSON) on stdout; returns the exit code.
int runBenchScale(const BenchScaleOptions& o);

}  // namespace saw
