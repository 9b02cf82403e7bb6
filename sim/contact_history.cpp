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
  // Every slot with a history, oriented from the lower id (seen from the other bead it is reversed), as
  // records of three reals.
  const int* owner = nl.slotOwners();
  const int* nb = nl.neighbours();
  const int reals = layout_.pairReals, records = recordsPerContact(reals);
  const std::size_t slots = pairHistory.empty() ? 0 : std::min(nl.slots(), pairHistory[0].size());
  for (std::size_t k = 0; k < slots; ++k) {
    bool any = false;
    for (int r = 0; r < reals; ++r) any = any || pairHistory[static_cast<std::size_t>(r)][k] != 0;
    if (!any) continue;
    const int a = p.id[static_cast<std::size_t>(owner[k])], b = p.id[static_cast<std::size_t>(nb[k])];
    const Real sign = a < b ? 1 : -1;
    for (int rec = 0; rec < records; ++rec) {
      PairSpring s{std::min(a, b), std::max(a, b), {0, 0, 0}};
      for (int c = 0; c < kRealsPerRecord; ++c) {
        const int r = rec * kRealsPerRecord + c;
        if (r < reals) s.spring[c] = sign * pairHistory[static_cast<std::size_t>(r)][k];
      }
      out.push_back(s);
    }
  }
}

void ContactHistory::detach(const Particles& p, const NeighbourList& nl) {
  if (!pairs() || !attached_) return;
  keyed_.clear();
  keyedFromSlots(p, nl, keyed_);
  attached_ = false;
}

void ContactHistory::attach(const Particles& p, const NeighbourList& nl) {
  if (!pairs()) return;
  const std::size_t slots = nl.slots();
  const int reals = layout_.pairReals, records = recordsPerContact(reals);
  pairHistory.resize(static_cast<std::size_t>(reals));
  pairNext.resize(static_cast<std::size_t>(reals));
  for (int r = 0; r < reals; ++r) {
    pairHistory[static_cast<std::size_t>(r)].assign(slots, 0);
    pairNext[static_cast<std::size_t>(r)].assign(slots, 0);
  }
  attached_ = true;
  if (keyed_.empty()) return;
  // Each contact finds its pair's slot among the few owned by the pair's lower index (the list's rule); a
  // pair that is no longer a slot has separated and its history is dropped. This runs serially at every
  // rebuild, so it scans a bead's own slots instead of searching all contacts for every slot.
  int maxId = -1;
  for (int id : p.id) maxId = std::max(maxId, id);
  beadOfId_.assign(static_cast<std::size_t>(maxId + 1), -1);
  for (std::size_t i = 0; i < p.size(); ++i) beadOfId_[static_cast<std::size_t>(p.id[i])] = static_cast<int>(i);
  const int* nb = nl.neighbours();
  for (std::size_t g = 0; g + static_cast<std::size_t>(records) <= keyed_.size(); g += static_cast<std::size_t>(records)) {
    const PairSpring& s = keyed_[g];
    if (s.idLow < 0 || s.idHigh > maxId) continue;
    const int a = beadOfId_[static_cast<std::size_t>(s.idLow)], b = beadOfId_[static_cast<std::size_t>(s.idHigh)];
    if (a < 0 || b < 0) continue;
    const int owner = std::min(a, b), partner = std::max(a, b);
    for (int k = nl.start(static_cast<std::size_t>(owner)), end = nl.start(static_cast<std::size_t>(owner) + 1);
         k < end; ++k) {
      if (nb[k] != partner) continue;
      // The history is the lower id's; the slot's is its owner's.
      const Real sign = owner == a ? 1 : -1;
      for (int r = 0; r < reals; ++r)
        pairHistory[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)] =
            sign * keyed_[g + static_cast<std::size_t>(r / kRealsPerRecord)].spring[r % kRealsPerRecord];
      break;
    }
  }
  keyed_.clear();
}

void ContactHistory::forgetBead(int id) {
  std::erase_if(keyed_, [id](const PairSpring& s) { return s.idLow == id || s.idHigh == id; });
}

void ContactHistory::commit() {
  if (pairs())
    for (std::size_t r = 0; r < pairHistory.size(); ++r) pairHistory[r].swap(pairNext[r]);
  if (walls()) {
    wallKey.swap(wallNextKey);
    wallHistory.swap(wallNext);
  }
}

void ContactHistory::clearWallSprings() {
  std::fill(wallKey.begin(), wallKey.end(), kNoWall);
  std::fill(wallHistory.begin(), wallHistory.end(), 0);
}

ContactHistoryState ContactHistory::state(const Particles& p, const NeighbourList& nl) const {
  ContactHistoryState s;
  if (pairs()) {
    if (attached_)
      keyedFromSlots(p, nl, s.pairs);
    else
      s.pairs = keyed_;
    // Stable: a contact's records keep their order.
    std::stable_sort(s.pairs.begin(), s.pairs.end(), keyLess);
  }
  if (walls()) {
    const int reals = layout_.wallReals, records = recordsPerContact(reals);
    for (std::size_t e = 0; e < wallKey.size(); ++e) {
      if (wallKey[e] == kNoWall) continue;
      const Real* h = &wallHistory[static_cast<std::size_t>(reals) * e];
      for (int rec = 0; rec < records; ++rec) {
        WallSpring w{static_cast<int>(e / kWallSprings), wallKey[e], {0, 0, 0}};
        for (int c = 0; c < kRealsPerRecord; ++c)
          if (rec * kRealsPerRecord + c < reals) w.spring[c] = h[rec * kRealsPerRecord + c];
        s.walls.push_back(w);
      }
    }
  }
  return s;
}

void ContactHistory::restore(const ContactHistoryState& s, std::size_t beads) {
  keyed_ = s.pairs;  // attach() needs no order between contacts
  attached_ = false;
  if (!walls()) return;
  const std::size_t reals = static_cast<std::size_t>(layout_.wallReals);
  const std::size_t records = static_cast<std::size_t>(recordsPerContact(layout_.wallReals));
  wallKey.assign(beads * kWallSprings, kNoWall);
  wallNextKey.assign(beads * kWallSprings, kNoWall);
  wallHistory.assign(reals * beads * kWallSprings, 0);
  wallNext.assign(reals * beads * kWallSprings, 0);
  // Entries of one bead fill its block from the first, in their saved order; a contact's records follow
  // one another.
  std::vector<int> fill(beads, 0);
  for (std::size_t g = 0; g + records <= s.walls.size(); g += records) {
    const WallSpring& w = s.walls[g];
    const std::size_t b = static_cast<std::size_t>(w.bead);
    if (w.bead < 0 || b >= beads || fill[b] >= kWallSprings) continue;
    const std::size_t e = b * kWallSprings + static_cast<std::size_t>(fill[b]++);
    wallKey[e] = w.key;
    for (std::size_t r = 0; r < reals; ++r)
      wallHistory[reals * e + r] = s.walls[g + r / kRealsPerRecord].spring[r % kRealsPerRecord];
  }
}

}  // namespace saw
