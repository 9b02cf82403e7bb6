// O(N) neighbour search: a uniform cell grid in the x-y plane (the slab is one bead thick) builds a
// half Verlet list (each pair once, j > i) with a skin, stored as CSR, plus the incidence lists that
// tell each bead which pair slots it belongs to. Pair forces are computed once per slot; each bead then
// sums its slots in slot order, so the result does not depend on the thread count.
// The list is rebuilt only when some bead has moved more than skin/2 since the last build.
#pragma once

#include <vector>

#include "sim/particles.h"
#include "sim/real.h"

namespace saw {

class NeighbourList {
 public:
  // domain: the container's x-y extent [m] (beads slightly outside are clamped into edge cells).
  void configure(Real xMin, Real xMax, Real yMin, Real yMax, Real maxDiameter, Real skin);
  // True when the list must be rebuilt (a bead moved more than skin/2, or the bead set changed).
  bool stale(const Particles& p) const;
  void invalidate() { valid_ = false; }
  void build(const Particles& p);

  // Pair slots owned by bead i are [start(i), start(i+1)); slot k pairs i with neighbours()[k] > i.
  int start(std::size_t i) const { return start_[i]; }
  const int* neighbours() const { return list_.data(); }
  std::size_t slots() const { return list_.size(); }
  // Slots bead i takes part in: incidence()[incidenceStart(i) .. incidenceStart(i+1)), each entry
  // 2*slot + (1 if i is the slot's second bead), in increasing slot order.
  int incidenceStart(std::size_t i) const { return incStart_[i]; }
  const int* incidence() const { return inc_.data(); }
  int builds() const { return builds_; }
  Real skin() const { return skin_; }

 private:
  Real xMin_ = 0, yMin_ = 0, cellSize_ = 0, cutoff_ = 0, skin_ = 0;
  int nx_ = 1, ny_ = 1;
  bool valid_ = false;
  int builds_ = 0;
  std::vector<int> cellStart_, cellOf_, sorted_;  // counting sort of beads by cell
  std::vector<int> start_, list_;                 // CSR half neighbour list
  std::vector<int> incStart_, inc_, incFill_;     // CSR incidence lists
  std::vector<Real> x0_, y0_, z0_;                // positions at the last build
};

}  // namespace saw
