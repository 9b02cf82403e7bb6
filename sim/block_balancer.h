// Which beads each thread of the step handles. Blocks are contiguous, start at multiples of kBeadChunk
// and are the same in every stage of a step. Their edges move so that the threads' measured busy times
// even out: the work per bead is far from uniform (beads on the teeth have wall contacts, a bed
// compressed against one end wall has more contacts), and an even split left one thread waiting ~10 %
// of the step at a barrier (balancing gave +9-15 % at N = 1000-4000 with two threads). The split only decides who computes what; results never depend on it.
#pragma once

#include <vector>

#include "sim/threading.h"

namespace saw {

class BlockBalancer {
 public:
  explicit BlockBalancer(int maxThreads = 1) : busy_(static_cast<std::size_t>(maxThreads), 0) {}
  // Thread t's block of n beads in a team of `team`: the balanced edges when they are for this team
  // size, else the even split. Safe to call from every thread (reads only).
  BeadRange block(int t, int team, long n) const;
  // Thread t's busy time in this step (each thread writes only its own slot).
  void record(int t, double seconds) { busy_[static_cast<std::size_t>(t)] += seconds; }
  // Serial, after each threaded step (team <= maxThreads): follows a change of n, and every kSteps
  // steps moves the edges toward equal busy time.
  void rebalance(int team, long n);

  static constexpr int kSteps = 16;  // enough steps that one preempted step does not steer the split

 private:
  std::vector<long> edges_;   // team + 1 entries, edges_[0] = 0, edges_.back() = n
  std::vector<double> busy_;  // per thread, accumulated since the last move
  std::vector<double> cost_;  // scratch of rebalance (kept, so the step allocates nothing)
  std::vector<long> next_;
  int steps_ = 0;
};

}  // namespace saw
