// Per-contact memory of the contact laws that keep one (Mindlin's tangential spring, sim/tangential_laws.h):
// a 3-vector per bead pair and per bead-wall contact. Pair springs live per neighbour-list slot while the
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

class ContactHistory {
 public:
  void configure(bool pairs, bool walls) {
    pairs_ = pairs;
    walls_ = walls;
  }
  bool pairs() const { return pairs_; }
  bool walls() const { return walls_; }

  // Pair springs. detach: before bead indices change or the list is rebuilt (no-op when already detached).
  // attach: after a build, the springs of the new slots from the keyed list.
  void detach(const Particles& p, const NeighbourList& nl);
  void attach(const Particles& p, const NeighbourList& nl);
  void forgetBead(int id);  // a removed bead's springs (detached) are dropped
  // Swap the next springs in: once per step, after the last force evaluation.
  void commit();

  // Wall springs follow the beads: their per-bead arrays (sim/bead_arrays.h), none when walls keep no
  // spring. The next springs move too: the force pass rewrites every bead's entries before they are read.
  template <class Fn>
  void forEachBeadArray(Fn&& fn) {
    if (!walls_) return;
    fn(wallKey, kWallSprings, kNoWall);
    fn(wallNextKey, kWallSprings, kNoWall);
    fn(wallSpring, 3 * kWallSprings, Real(0));
    fn(wallNext, 3 * kWallSprings, Real(0));
  }
  void clearWallSprings();  // the wall's features changed (a gate opened): no spring refers to them

  // The canonical form for SimState (pairs sorted by id pair, walls by bead index and entry), and back.
  ContactHistoryState state(const Particles& p, const NeighbourList& nl) const;
  void restore(const ContactHistoryState& s, std::size_t beads);

  // Per slot: committed springs (read by the force pass) and next ones (written), x/y/z arrays. The spring
  // of slot k is the displacement of its first bead relative to its second, in the contact plane [m].
  std::array<AlignedVector<Real>, 3> pairSpring, pairNext;
  // Per bead b and entry e, at b * kWallSprings + e: wall key and spring (x, y, z interleaved).
  AlignedVector<int> wallKey, wallNextKey;
  AlignedVector<Real> wallSpring, wallNext;

 private:
  void keyedFromSlots(const Particles& p, const NeighbourList& nl, std::vector<PairSpring>& out) const;
  bool pairs_ = false, walls_ = false;
  bool attached_ = false;               // pairSpring matches the neighbour list's slots
  std::vector<PairSpring> keyed_;       // detached springs, one per id pair (in no particular order)
  std::vector<int> beadOfId_;           // attach's index of each bead id, -1 for ids not in the cell
};

}  // namespace saw
