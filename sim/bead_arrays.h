// The moves every per-bead array makes together. Each owner of per-bead data (Particles, Gear's history,
// the wall springs, the neighbour list's positions at its last build) lists its arrays once, in a member
// `template <class Fn> void forEachBeadArray(Fn&& fn)`, as fn(vector, stride, fill): `stride` entries per
// bead (bead b at [b * stride, (b + 1) * stride)), `fill` the value of a new bead's entries. World runs
// one of the moves below over every owner's list, so adding, removing and re-sorting beads cannot leave
// one array behind.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "sim/cache_aligned.h"
#include "sim/real.h"

namespace saw {

// Appends one bead's entries (fill) to every array.
struct AppendBead {
  template <class V>
  void operator()(V& v, std::size_t stride, typename V::value_type fill) const {
    v.insert(v.end(), stride, fill);
  }
};

// Removes bead i by moving the last bead's entries into its place (the order Particles::removeSwap keeps).
struct RemoveBeadBySwap {
  std::size_t i, last;
  template <class V>
  void operator()(V& v, std::size_t stride, typename V::value_type) const {
    if (v.empty()) return;  // an array this scene does not keep
    std::copy_n(v.begin() + static_cast<long>(last * stride), stride, v.begin() + static_cast<long>(i * stride));
    v.resize(last * stride);
  }
};

// Reorders every array: the bead at index order[k] moves to index k (order is a permutation). Kept
// between re-sorts, its scratch buffers grow once, so a re-sort allocates nothing after the first.
class PermuteBeads {
 public:
  PermuteBeads& by(const std::vector<int>& order) {
    order_ = &order;
    return *this;
  }
  void operator()(AlignedVector<Real>& v, std::size_t stride, Real) { apply(v, stride, real_); }
  void operator()(AlignedVector<int>& v, std::size_t stride, int) { apply(v, stride, int_); }
  void operator()(std::vector<Real>& v, std::size_t stride, Real) { apply(v, stride, plainReal_); }

 private:
  template <class V>
  void apply(V& v, std::size_t stride, V& scratch) {
    if (v.empty()) return;  // an array this scene does not keep
    const std::vector<int>& order = *order_;
    scratch.resize(v.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      std::copy_n(v.begin() + static_cast<long>(static_cast<std::size_t>(order[k]) * stride), stride,
                  scratch.begin() + static_cast<long>(k * stride));
    v.swap(scratch);
  }
  const std::vector<int>* order_ = nullptr;
  AlignedVector<Real> real_;
  AlignedVector<int> int_;
  std::vector<Real> plainReal_;
};

}  // namespace saw
