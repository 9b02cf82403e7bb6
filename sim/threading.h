// Threading of the step. One team of threads runs a whole series of steps (World::advanceTo): each thread
// takes the same block of beads in every stage, so a bead's data stays in one core's cache, and stages
// that need other blocks' results are separated by barriers. The team's barrier spins (SpinBarrier): on
// the 2-core virtual machines we measure on, libgomp's barrier and fork/join make a futex system call at
// every completion. A serial run (one thread, or a small scene) enters no OpenMP construct at all.
// Nothing sums across beads in a thread-dependent order, so results never depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <optional>
#include <thread>

#include <omp.h>

#include "sim/cache_aligned.h"

namespace saw {

// Below this many beads (two chunks per thread of a pair) the step runs serially: the barriers and the
// uneven stages cost more than they save.
constexpr long kMinBeadsPerThreadedLoop = 256;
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

// A sense-counting barrier for a team of fixed size that waits by spinning. Measured on this project's
// 2-core machines (2e5 barriers, 2 threads): 0.4 us per barrier, against 1.5 us for `omp barrier` and
// 1.9 us for std::barrier, both of which make a futex call at each completion; an `omp parallel`
// fork/join costs 3.3-3.8 us. After kSpins polls (a PAUSE is ~65 cycles on Zen, so ~20-40 us, longer
// than the waits of a step but for a neighbour rebuild) it yields the core at every poll, so a team that
// shares its cores with other work (more threads than cores, sweeps running jobs side by side) does not
// starve the thread it waits for. With 16384 polls, 3 threads on 2 cores took ~0.3 ms per barrier.
class SpinBarrier {
 public:
  explicit SpinBarrier(int team) : team_(team) {}
  void wait() {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == team_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);  // publishes every thread's writes
      return;
    }
    for (int polls = 0; generation_.load(std::memory_order_acquire) == generation; ++polls) {
      if (polls < kSpins)
        pause();
      else
        std::this_thread::yield();
    }
  }

 private:
  static constexpr int kSpins = 1 << 10;
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  alignas(kCacheLine) std::atomic<int> arrived_{0};
  alignas(kCacheLine) std::atomic<unsigned> generation_{0};
  int team_;
};

// What a thread of a team knows about it: its number, the team size, and the team's barrier.
class Team {
 public:
  Team(int thread, int size, SpinBarrier* barrier) : thread_(thread), size_(size), barrier_(barrier) {}
  int thread() const { return thread_; }
  int size() const { return size_; }
  bool lead() const { return thread_ == 0; }  // thread 0 does the serial parts and times the stages
  // Every thread of the team waits here; in a team of one it does nothing.
  void barrier() const {
    if (barrier_) barrier_->wait();
  }

 private:
  int thread_, size_;
  SpinBarrier* barrier_;
};

// Runs body(team) once per thread of a team; serially (a team of one, no OpenMP call) for a single
// thread or a scene of fewer than kMinBeadsPerThreadedLoop beads.
template <class Body>
void runTeam(int threads, long n, Body&& body) {
  if (threads > 1 && n >= kMinBeadsPerThreadedLoop) {
    std::optional<SpinBarrier> barrier;
#pragma omp parallel num_threads(threads)
    {
      // OpenMP may grant fewer threads than asked for (nested regions, thread limits): the barrier
      // counts the team it got.
#pragma omp single
      barrier.emplace(omp_get_num_threads());
      body(Team(omp_get_thread_num(), omp_get_num_threads(), &*barrier));
    }
  } else {
    body(Team(0, 1, nullptr));
  }
}

}  // namespace saw
