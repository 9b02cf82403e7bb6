// BlockBalancer: the blocks always tile [0, n) in chunk-aligned pieces, and the edges move toward equal
// busy time. Busy times here are synthetic (a cost per bead that differs between the two halves of the
// index range), so the balanced edge is known exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/block_balancer.h"

namespace saw {
namespace {

void expectTiling(const BlockBalancer& b, int team, long n) {
  long expectBegin = 0;
  for (int t = 0; t < team; ++t) {
    const BeadRange r = b.block(t, team, n);
    EXPECT_EQ(r.begin, expectBegin) << "thread " << t;
    EXPECT_LE(r.begin, r.end);
    EXPECT_EQ(r.begin % kBeadChunk, 0) << "block edges must be chunk-aligned (monitors sum per chunk)";
    expectBegin = r.end;
  }
  EXPECT_EQ(expectBegin, n);
}

// Cost of beads [a, b) when beads below `split` cost `lo` each and the others `hi`.
double cost(long a, long b, long split, double lo, double hi) {
  const long below = std::max(0L, std::min(b, split) - a), above = (b - a) - below;
  return lo * static_cast<double>(below) + hi * static_cast<double>(above);
}

TEST(BlockBalancer, EvenSplitBeforeAnyTiming) {
  BlockBalancer b(2);
  expectTiling(b, 2, 1000);
  EXPECT_EQ(b.block(0, 2, 1000).end, 512);  // 16 chunks of 64: 8 each, the last one short
}

TEST(BlockBalancer, EdgeMovesToEqualBusyTime) {
  // Beads 0..1279 cost 3 units, 1280..2559 cost 1: the work splits in equal halves near bead 854, where
  // the edge must settle.
  const long n = 2560, split = 1280;
  const double lo = 3, hi = 1;
  const double total = cost(0, n, split, lo, hi);
  // Smallest e with cost(0, e) >= total / 2.
  long balanced = 0;
  while (cost(0, balanced, split, lo, hi) < total / 2) ++balanced;
  BlockBalancer b(2);
  b.rebalance(2, n);  // first call sizes the edges (even split)
  for (int round = 0; round < 12; ++round) {
    for (int s = 0; s < BlockBalancer::kSteps; ++s) {
      for (int t = 0; t < 2; ++t) {
        const BeadRange r = b.block(t, 2, n);
        b.record(t, cost(r.begin, r.end, split, lo, hi));
      }
      b.rebalance(2, n);
      expectTiling(b, 2, n);
    }
  }
  // The estimate assumes uniform cost inside each block, so each round halves the distance to a point
  // that itself converges to the balanced edge; 12 rounds leave it within two chunks.
  EXPECT_NEAR(static_cast<double>(b.block(0, 2, n).end), static_cast<double>(balanced), 2.0 * kBeadChunk);
  const BeadRange r0 = b.block(0, 2, n), r1 = b.block(1, 2, n);
  const double c0 = cost(r0.begin, r0.end, split, lo, hi), c1 = cost(r1.begin, r1.end, split, lo, hi);
  EXPECT_LT(std::abs(c0 - c1) / total, 0.1) << "busy times must end within 10 % of each other";
}

TEST(BlockBalancer, FollowsAChangeOfBeadCount) {
  BlockBalancer b(3);
  b.rebalance(3, 2000);
  expectTiling(b, 3, 2000);
  b.rebalance(3, 130);  // beads left: the blocks are clamped into the new range
  expectTiling(b, 3, 130);
  b.rebalance(3, 131);
  expectTiling(b, 3, 131);
  // Another team size than the edges were made for: the even split.
  expectTiling(b, 2, 131);
}

}  // namespace
}  // namespace saw
