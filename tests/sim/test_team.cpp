// The team of threads that runs a series of steps (sim/threading.h): its spinning barrier must order
// every thread's writes before every thread's reads, round after round, or the step reads half-written
// forces.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "sim/threading.h"

namespace saw {
namespace {

// Each round every thread writes its slot, waits, then reads all slots; a second barrier keeps the next
// round's writes away from this round's reads. Plain (non-atomic) slots: only the barrier orders them, so
// a barrier that let one thread through early would make some thread read a stale round.
TEST(Team, BarrierOrdersWritesBeforeReadsEveryRound) {
  constexpr int kRounds = 5000;
  for (int threads : {2, 3}) {
    std::vector<long> slot(static_cast<std::size_t>(threads) * 16, -1);  // one cache line apart
    std::atomic<long> stale{0};
    std::atomic<int> teamSize{0};
    runTeam(threads, kMinBeadsPerThreadedLoop, [&](const Team& team) {
      if (team.lead()) teamSize = team.size();
      for (long round = 0; round < kRounds; ++round) {
        slot[static_cast<std::size_t>(team.thread()) * 16] = round;
        team.barrier();
        for (int k = 0; k < team.size(); ++k)
          if (slot[static_cast<std::size_t>(k) * 16] != round) ++stale;
        team.barrier();
      }
    });
    EXPECT_EQ(teamSize.load(), threads) << "OpenMP granted fewer threads than asked for";
    EXPECT_EQ(stale.load(), 0) << threads << " threads";
  }
}

// A small scene, or one thread, runs as a team of one without OpenMP: the barrier does nothing.
TEST(Team, SmallScenesRunSerially) {
  int calls = 0, size = 0;
  runTeam(4, kMinBeadsPerThreadedLoop - 1, [&](const Team& team) {
    ++calls;
    size = team.size();
    team.barrier();
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(size, 1);
  runTeam(1, 1 << 20, [&](const Team& team) { size = team.size(); });
  EXPECT_EQ(size, 1);
}

}  // namespace
}  // namespace saw
