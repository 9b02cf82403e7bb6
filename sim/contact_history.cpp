#include "sim/contact_history.h"

#include <algorithm>
#include <tuple>

namespace saw {
namespace {

bool keyLess(const PairSpring& a, const PairSpring& b) {
  return std::tie(a.idLow, a.idHigh) < std::tie(b.idLow, b.idHigh);
}

}  // namespace

void ContactHistory::keyedFromSlots(const Particles& p, const NeighbourList& nl, std::vector<PairSpring>& out) const {
  // Every slot with a spring, oriented from the lower id (a spring seen from the other bead is reversed).
  const int* owner = nl.slotOwners();
  const int* nb = nl.neighbours();
  for (std::size_t k = 0; k < nl.slots() && k < pairSpring[0].size(); ++k) {
    const Real sx = pairSpring[0][k], sy = pairSpring[1][k], sz = pairSpring[2][k];
    if (sx == 0 && sy == 0 && sz == 0) continue;
    const int a = p.id[static_cast<std::size_t>(owner[k])], b = p.id[static_cast<std::size_t>(nb[k])];
    if (a < b)
      out.push_back({a, b, {sx, sy, sz}});
    else
      out.push_back({b, a, {-sx, -sy, -sz}});
  }
}

void ContactHistory::detach(const Particles& p, const NeighbourList& nl) {
  if (!pairs_ || !attached_) return;
  keyed_.clear();
  keyedFromSlots(p, nl, keyed_);
  attached_ = false;
}

void ContactHistory::attach(const Particles& p, const NeighbourList& nl) {
  if (!pairs_) return;
  const std::size_t slots = nl.slots();
  for (int c = 0; c < 3; ++c) {
    pairSpring[c].assign(slots, 0);
    pairNext[c].assign(slots, 0);
  }
  attached_ = true;
  if (keyed_.empty()) return;
  // Each spring finds its pair's slot among the few owned by the pair's lower index (the list's rule); a
  // pair that is no longer a slot has separated and its spring is dropped. This runs serially at every
  // rebuild, so it scans a bead's own slots instead of searching all springs for every slot.
  int maxId = -1;
  for (int id : p.id) maxId = std::max(maxId, id);
  beadOfId_.assign(static_cast<std::size_t>(maxId + 1), -1);
  for (std::size_t i = 0; i < p.size(); ++i) beadOfId_[static_cast<std::size_t>(p.id[i])] = static_cast<int>(i);
  const int* nb = nl.neighbours();
  for (const PairSpring& s : keyed_) {
    if (s.idLow < 0 || s.idHigh > maxId) continue;
    const int a = beadOfId_[static_cast<std::size_t>(s.idLow)], b = beadOfId_[static_cast<std::size_t>(s.idHigh)];
    if (a < 0 || b < 0) continue;
    const int owner = std::min(a, b), partner = std::max(a, b);
    for (int k = nl.start(static_cast<std::size_t>(owner)), end = nl.start(static_cast<std::size_t>(owner) + 1);
         k < end; ++k) {
      if (nb[k] != partner) continue;
      // The spring is the lower id's displacement; the slot's is its owner's.
      const Real sign = owner == a ? 1 : -1;
      for (int c = 0; c < 3; ++c) pairSpring[c][static_cast<std::size_t>(k)] = sign * s.spring[c];
      break;
    }
  }
  keyed_.clear();
}

void ContactHistory::forgetBead(int id) {
  std::erase_if(keyed_, [id](const PairSpring& s) { return s.idLow == id || s.idHigh == id; });
}

void ContactHistory::commit() {
  if (pairs_)
    for (int c = 0; c < 3; ++c) pairSpring[c].swap(pairNext[c]);
  if (walls_) {
    wallKey.swap(wallNextKey);
    wallSpring.swap(wallNext);
  }
}

void ContactHistory::clearWallSprings() {
  std::fill(wallKey.begin(), wallKey.end(), kNoWall);
  std::fill(wallSpring.begin(), wallSpring.end(), 0);
}

ContactHistoryState ContactHistory::state(const Particles& p, const NeighbourList& nl) const {
  ContactHistoryState s;
  if (pairs_) {
    if (attached_)
      keyedFromSlots(p, nl, s.pairs);
    else
      s.pairs = keyed_;
    std::sort(s.pairs.begin(), s.pairs.end(), keyLess);
  }
  if (walls_) {
    for (std::size_t e = 0; e < wallKey.size(); ++e) {
      if (wallKey[e] == kNoWall) continue;
      s.walls.push_back({static_cast<int>(e / kWallSprings), wallKey[e],
                         {wallSpring[3 * e], wallSpring[3 * e + 1], wallSpring[3 * e + 2]}});
    }
  }
  return s;
}

void ContactHistory::restore(const ContactHistoryState& s, std::size_t beads) {
  keyed_ = s.pairs;  // attach() needs no order
  attached_ = false;
  if (!walls_) return;
  wallKey.assign(beads * kWallSprings, kNoWall);
  wallNextKey.assign(beads * kWallSprings, kNoWall);
  wallSpring.assign(3 * beads * kWallSprings, 0);
  wallNext.assign(3 * beads * kWallSprings, 0);
  // Entries of one bead fill its block from the first, in their saved order.
  std::vector<int> fill(beads, 0);
  for (const WallSpring& w : s.walls) {
    const std::size_t b = static_cast<std::size_t>(w.bead);
    if (w.bead < 0 || b >= beads || fill[b] >= kWallSprings) continue;
    const std::size_t e = b * kWallSprings + static_cast<std::size_t>(fill[b]++);
    wallKey[e] = w.key;
    for (int c = 0; c < 3; ++c) wallSpring[3 * e + static_cast<std::size_t>(c)] = w.spring[c];
  }
}

}  // namespace saw
