#include "sim/block_balancer.h"

#include <algorithm>
#include <cmath>

namespace saw {

BeadRange BlockBalancer::block(int t, int team, long n) const {
  if (static_cast<int>(edges_.size()) != team + 1 || edges_.back() != n) return blockOf(n, t, team);
  return {edges_[static_cast<std::size_t>(t)], edges_[static_cast<std::size_t>(t) + 1]};
}

void BlockBalancer::rebalance(int team, long n) {
  const std::size_t T = static_cast<std::size_t>(team);
  if (edges_.size() != T + 1) {
    edges_.resize(T + 1);
    for (std::size_t t = 0; t <= T; ++t) edges_[t] = t < T ? blockOf(n, static_cast<int>(t), team).begin : n;
    std::fill(busy_.begin(), busy_.end(), 0);
    steps_ = 0;
    return;
  }
  if (edges_.back() != n) {
    // Beads left or arrived (continuous flow): keep the split, clamped into the new range and aligned.
    for (std::size_t t = 1; t < T; ++t) edges_[t] = std::min(edges_[t], n / kBeadChunk * kBeadChunk);
    edges_[T] = n;
  }
  if (++steps_ < kSteps) return;
  steps_ = 0;
  // Busy time per bead of each block, as a cumulative cost over the bead index; the new edges cut it
  // into equal parts. Half the move per round: timings are noisy, and the cost moves with the beads.
  std::vector<double>& cost = cost_;
  cost.assign(T + 1, 0);
  for (std::size_t t = 0; t < T; ++t) cost[t + 1] = cost[t] + std::max(busy_[t], 0.0);
  std::fill(busy_.begin(), busy_.end(), 0);
  if (!(cost[T] > 0)) return;
  std::vector<long>& next = next_;
  next.assign(edges_.begin(), edges_.end());
  for (std::size_t k = 1; k < T; ++k) {
    const double want = cost[T] * static_cast<double>(k) / static_cast<double>(T);
    std::size_t t = 0;
    while (t + 1 < T && cost[t + 1] < want) ++t;
    const double span = cost[t + 1] - cost[t];
    const double frac = span > 0 ? (want - cost[t]) / span : 0.5;
    const double target = static_cast<double>(edges_[t]) + frac * static_cast<double>(edges_[t + 1] - edges_[t]);
    const double moved = 0.5 * (static_cast<double>(edges_[k]) + target);
    next[k] = std::lround(moved / kBeadChunk) * kBeadChunk;
  }
  for (std::size_t k = 1; k < T; ++k) next[k] = std::clamp(next[k], next[k - 1], n / kBeadChunk * kBeadChunk);
  edges_.swap(next);
}

}  // namespace saw
