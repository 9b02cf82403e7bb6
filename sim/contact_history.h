// Per-contact memory of the contact laws that keep one: each law of a scene declares kHistory reals per
// contact (sim/contact_law_table.h) and reads its own slice of them at its offset (the tangential law's
// first, then the rolling law's: HistoryLayout, sim/contact_law_table.h). Every law's history is a vector of the first body
// relative to the second, so it changes sign when a pair is seen from its other bead. Pair history
// lives per neighbour-list slot while the
// list is current; whenever bead indices change (a rebuild, a spatial re-sort, a removal) they are
// detached into a list keyed by the two bead ids and attached to the new slots by id, as LAMMPS'
// fix_neigh_history keys history by the partner's tag. Wall springs live per bead (kWallSprings entries,
// keyed by the wall feature) and move with the bead's index. A scene whose laws keep no history leaves
// every array here empty.
//
// Double buffering: the force pass reads the committed springs and writes the next ones (every slot of its
// block: untouched slots to zero), and the step commits them once. A second force evaluation within one
// step (the drive start, docs/MODEL.md §1.8) therefore recomputes the same springs instead of adding dt twice.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "sim/cache_aligned.h"
#include "sim/contact_law_table.h"
#include "sim/neighbour_list.h"
#include "sim/particles.h"
#include "sim/real.h"
#include "sim/sim_state.h"

namespace saw {

// Wall-feature keys of a bead's wall springs: faces 1 + face index, convex corners -(1 + vertex index),
// the two plates two reserved values; 0 marks an empty entry.
constexpr int kNoWall = 0;
constexpr int kPlateLowKey = 0x7ffffff0, kPlateHighKey = 0x7ffffff1;
constexpr int kWallSprings = 8;  // entries per bead, as many as a bead's wall contacts (wall_forces.cpp)

// In SimState (sim/sim_state.h) a contact's history is written as records of three reals, as many as it
// needs (zeros fill the last one), each carrying the contact's key.
constexpr int kRealsPerRecord = 3;
constexpr int recordsPerContact(int reals) { return (reals + kRealsPerRecord - 1) / kRealsPerRecord; }

class ContactHistory {
 public:
  void configure(const HistoryLayout& layout) { layout_ = layout; }
  const HistoryLayout& layout() const { return layout_; }
  bool pairs() const { return layout_.pairReals > 0; }
  bool walls() const { return layout_.wallReals > 0; }

  // Pair springs. detach: before bead indices change or the list is rebuilt (no-op when already detached).
  // attach: after a build, the springs of the new slots from the keyed list.
  void detach(const Particles& p, const NeighbourList& nl);
  void attach(const Particles& p, const NeighbourList& nl);
  void forgetBead(int id);  // a removed bead's history (detached) is dropped
  // Swap the next springs in: once per step, after the last force evaluation.
  void commit();

  // Wall springs follow the beads: their per-bead arrays (sim/bead_arrays.h), none when walls keep no
  // spring. The next springs move too: the force pass rewrites every bead's entries before they are read.
  template <class Fn>
  void forEachBeadArray(Fn&& fn) {
    if (!walls()) return;
    const std::size_t reals = static_cast<std::size_t>(layout_.wallReals);
    fn(wallKey, kWallSprings, kNoWall);
    fn(wallNextKey, kWallSprings, kNoWall);
    fn(wallHistory, reals * kWallSprings, Real(0));
    fn(wallNext, reals * kWallSprings, Real(0));
  }
  void clearWallSprings();  // the wall's features changed (a gate opened): no spring refers to them

  // The canonical form for SimState (pairs sorted by id pair, walls by bead index and entry), and back.
  ContactHistoryState state(const Particles& p, const NeighbourList& nl) const;
  void restore(const ContactHistoryState& s, std::size_t beads);

  // Per real r of layout().pairReals and slot k, at [r][k]: committed history (read by the force pass) and
  // the next one (written). Slot k's history is its first bead's, relative to its second.
  std::vector<AlignedVector<Real>> pairHistory, pairNext;
  // Per bead b and entry e, at b * kWallSprings + e: wall key, and its layout().wallReals reals interleaved
  // (entry x at wallReals * x).
  AlignedVector<int> wallKey, wallNextKey;
  AlignedVector<Real> wallHistory, wallNext;

 private:
  void keyedFromSlots(const Particles& p, const NeighbourList& nl, std::vector<PairSpring>& out) const;
  HistoryLayout layout_;
  bool attached_ = false;               // pairHistory matches the neighbour list's slots
  std::vector<PairSpring> keyed_;       // detached records, recordsPerContact of each id pair in a row
  std::vector<int> beadOfId_;           // attach's index of each bead id, -1 for ids not in the cell
};

}  // namespace saw
