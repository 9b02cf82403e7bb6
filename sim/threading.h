// Threading of the step. One OpenMP parallel region per step (World::step): each thread takes the same
// static block of beads in every stage, so a bead's data stays in one core's cache, and stages that
// need other blocks' results are separated by barriers. A fork/join or a barrier costs 1.5-3 us on the
// 2-core machines we measure on (and `omp parallel if(false)` still ~1.4 us), so the step has one fork
// and few barriers, and a serial run enters no OpenMP construct at all.
// Nothing sums across beads in a thread-dependent order, so results never depend on the thread count.
#pragma once

#include <algorithm>

#include <omp.h>

namespace saw {

// Below this many beads the step runs serially: the fork and barriers cost more than they save.
constexpr long kMinBeadsPerThreadedLoop = 512;
// Blocks start at multiples of this (64 doubles = 8 cache lines), so no two threads write one cache line
// and the monitors' per-chunk partial sums never straddle two blocks.
constexpr long kBeadChunk = 64;

struct BeadRange {
  long begin = 0, end = 0;
};

// How many chunks n beads fill (the last one may be short).
inline long chunksOf(long n) { return (n + kBeadChunk - 1) / kBeadChunk; }

// Thread t's block of n beads when T threads share them evenly (BlockBalancer moves the edges).
inline BeadRange blockOf(long n, int t, int threads) {
  const long chunks = chunksOf(n);
  auto edge = [&](int k) { return std::min(n, chunks * k / threads * kBeadChunk); };
  return {edge(t), edge(t + 1)};
}

// Runs body(t, T) once per thread t of a team of T; serially (T = 1, no OpenMP call) for a single
// thread or a scene of fewer than kMinBeadsPerThreadedLoop beads. Inside, teamBarrier() separates stages.
template <class Body>
void runTeam(int threads, long n, Body&& body) {
  if (threads > 1 && n >= kMinBeadsPerThreadedLoop) {
#pragma omp parallel num_threads(threads)
    body(omp_get_thread_num(), omp_get_num_threads());
  } else {
    body(0, 1);
  }
}

// Every thread of the team waits here; outside a parallel region (serial run) it does nothing.
inline void teamBarrier() {
#pragma omp barrier
}

}  // namespace saw
