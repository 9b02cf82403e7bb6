// O(N) neighbour search: a uniform cell grid builds a half Verlet list (each pair once, j > i) with a skin, stored as CSR, plus the partner lists that tell
// each bead which slots it is the second bead of. Pair forces are computed once per slot by the slot's
// owner, which sums its own side on the way; each bead then adds its partner shares in slot order, so the
// result does not depend on the thread count.
// The list is rebuilt only when some bead has moved more than skin/2 since the last build.
// The grid is in the x-y plane for a monolayer (one bead across the gap: one cell in z), and 3D for a
// layered cell whose gap holds at least two cells (configureDepth): a wide box does not scan its whole
// depth for every bead.
#pragma once

#include <vector>

#include "sim/particles.h"
#include "sim/sim_state.h"
#include "sim/real.h"
#include "sim/threading.h"

namespace saw {

class NeighbourList {
 public:
  // domain: the container's x-y extent [m] (beads slightly outside are clamped into edge cells).
  void configure(Real xMin, Real xMax, Real yMin, Real yMax, Real maxDiameter, Real skin);
  // Cells across z in [0, gap] (after configure): as many as fit at the cutoff, one below two cutoffs,
  // which keeps a monolayer's grid, scan order and slots exactly those of the x-y grid.
  void configureDepth(Real gap);
  int depthCells() const { return nz_; }
  // True when the list must be rebuilt because of the beads of r (one moved more than skin/2), or
  // because the bead set changed. Each thread asks for its block; the list is stale if any block is.
  bool movedTooFar(const Particles& p, BeadRange r) const;
  void invalidate() { valid_ = false; }
  void build(const Particles& p);
  // The rebuild decision's state, and the list rebuilt from it: a build from the saved positions in the
  // same bead order gives the same slots as the build they were saved after.
  NeighbourState state() const;
  void restore(const Particles& p, const NeighbourState& s);
  // The positions at the last build, one per bead (sim/bead_arrays.h). A changed bead set invalidates
  // the list, so a moved entry is only ever overwritten; keeping them per bead keeps the sizes right.
  template <class Fn>
  void forEachBeadArray(Fn&& fn) {
    fn(x0_, 1, Real(0));
    fn(y0_, 1, Real(0));
    fn(z0_, 1, Real(0));
  }
  // The beads in cell order, columns left to right, each column bottom to top (and, in a 3D grid, each
  // cell of the x-y grid back to front): order[k] is the bead
  // that should sit at index k. Applied before a build (World), beads that touch sit close in memory and
  // each thread's block of beads is a vertical strip of the cell, which it shares with the next thread
  // only along one edge.
  void spatialOrder(const Particles& p, std::vector<int>& order);

  // Pair slots owned by bead i are [start(i), start(i+1)); slot k pairs i with neighbours()[k] > i.
  int start(std::size_t i) const { return start_[i]; }
  const int* neighbours() const { return list_.data(); }
  // slotOwners()[k] is the first bead i of slot k (the inverse of start), so a pass can run over a block's
  // slots as one flat loop.
  const int* slotOwners() const { return owner_.data(); }
  std::size_t slots() const { return list_.size(); }
  // Slots in which bead j is the second bead: partnerSlots()[partnerStart(j) .. partnerStart(j+1)), in
  // increasing slot order.
  int partnerStart(std::size_t j) const { return partnerStart_[j]; }
  const int* partnerSlots() const { return partnerSlots_.data(); }
  int builds() const { return builds_; }
  Real skin() const { return skin_; }

 private:
  Real xMin_ = 0, yMin_ = 0, cellSize_ = 0, cutoff_ = 0, skin_ = 0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  Real zCell_ = 1;  // cell depth across the gap [m] (nz_ > 1)
  bool valid_ = false;
  int builds_ = 0;
  std::vector<int> cellStart_, cellOf_, sorted_;  // counting sort of beads by cell
  void sortIntoCells(const Particles& p);
  template <bool kDepth>
  void scanCells(const Real* x, const Real* y, const Real* z, std::size_t n);  // the slots, into list_
  std::vector<int> start_, list_, owner_;         // CSR half neighbour list, owner of each slot
  std::vector<int> partnerStart_, partnerSlots_, partnerFill_;  // CSR partner lists
  std::vector<Real> x0_, y0_, z0_;                // positions at the last build
};

}  // namespace saw
