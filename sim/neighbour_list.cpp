#include "sim/neighbour_list.h"

#include <algorithm>
#include <cmath>

#include "sim/clamped_index.h"

namespace saw {

void NeighbourList::configure(Real xMin, Real xMax, Real yMin, Real yMax, Real maxDiameter, Real skin) {
  skin_ = skin;
  cutoff_ = maxDiameter + skin;
  cellSize_ = cutoff_;
  xMin_ = xMin - cellSize_;
  yMin_ = yMin - cellSize_;
  nx_ = std::max(1, static_cast<int>(std::ceil((xMax - xMin) / cellSize_)) + 2);
  ny_ = std::max(1, static_cast<int>(std::ceil((yMax - yMin) / cellSize_)) + 2);
  nz_ = 1;
  cellStart_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  valid_ = false;
}

void NeighbourList::configureDepth(Real gap) {
  // Cells at least one cutoff deep, so that every partner within the cutoff is in the 3 cells around a
  // bead's own; a bead outside [0, gap] (overlapping a plate) is clamped into the edge cell, whose
  // partners are then still in reach.
  nz_ = std::max(1, static_cast<int>(std::floor(gap / cutoff_)));
  zCell_ = gap / nz_;
  cellStart_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_ + 1, 0);
  valid_ = false;
}

bool NeighbourList::movedTooFar(const Particles& p, BeadRange r) const {
  if (!valid_ || x0_.size() != p.size()) return true;
  const Real limit2 = 0.25 * skin_ * skin_;
  const Real* x = p.pos[0].data();
  const Real* y = p.pos[1].data();
  const Real* z = p.pos[2].data();
  bool moved = false;
  for (long i = r.begin; i < r.end; ++i) {
    const Real dx = x[i] - x0_[i], dy = y[i] - y0_[i], dz = z[i] - z0_[i];
    moved |= dx * dx + dy * dy + dz * dz > limit2;
  }
  return moved;
}

void NeighbourList::spatialOrder(const Particles& p, std::vector<int>& order) {
  sortIntoCells(p);
  order.assign(sorted_.begin(), sorted_.end());
}

void NeighbourList::sortIntoCells(const Particles& p) {
  const std::size_t n = p.size();
  const Real* x = p.pos[0].data();
  const Real* y = p.pos[1].data();
  const Real* z = p.pos[2].data();
  cellOf_.resize(n);
  sorted_.resize(n);
  std::fill(cellStart_.begin(), cellStart_.end(), 0);
  // Counting sort of beads into cells (clamped, so an escaping bead never indexes out of range).
  auto cellIndex = [&](Real px, Real py, Real pz) {
    const int cx = clampedIndex((px - xMin_) / cellSize_, nx_);
    const int cy = clampedIndex((py - yMin_) / cellSize_, ny_);
    if (nz_ == 1) return cx * ny_ + cy;  // column-major: see spatialOrder
    const int cz = clampedIndex(pz / zCell_, nz_);
    return (cx * ny_ + cy) * nz_ + cz;
  };
  for (std::size_t i = 0; i < n; ++i) {
    // A NaN position maps to cell 0 instead of undefined behaviour; the monitor stops the run.
    const Real px = std::isfinite(x[i]) ? x[i] : xMin_, py = std::isfinite(y[i]) ? y[i] : yMin_;
    const Real pz = std::isfinite(z[i]) ? z[i] : 0;
    cellOf_[i] = cellIndex(px, py, pz);
    ++cellStart_[cellOf_[i] + 1];
  }
  for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  {
    std::vector<int>& fill = start_;  // reuse as a cursor before it holds the CSR offsets
    fill.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted_[fill[cellOf_[i]]++] = static_cast<int>(i);
  }
}

template <bool kDepth>
void NeighbourList::scanCells(const Real* x, const Real* y, const Real* z, std::size_t n) {
  const Real cut2 = cutoff_ * cutoff_;
  const int nz = kDepth ? nz_ : 1;
  for (std::size_t i = 0; i < n; ++i) {
    start_[i] = static_cast<int>(list_.size());
    const int c = cellOf_[i], column = kDepth ? c / nz : c, cz = kDepth ? c % nz : 0;
    const int cx = column / ny_, cy = column % ny_;
    for (int ox = std::max(0, cx - 1); ox <= std::min(nx_ - 1, cx + 1); ++ox)
      for (int oy = std::max(0, cy - 1); oy <= std::min(ny_ - 1, cy + 1); ++oy)
        for (int oz = kDepth ? std::max(0, cz - 1) : 0; oz <= (kDepth ? std::min(nz - 1, cz + 1) : 0); ++oz) {
          const int cell = kDepth ? (ox * ny_ + oy) * nz + oz : ox * ny_ + oy;
          for (int k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
            const int j = sorted_[k];
            if (j <= static_cast<int>(i)) continue;
            const Real dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
            if (dx * dx + dy * dy + dz * dz < cut2) list_.push_back(j);
          }
        }
  }
}

void NeighbourList::build(const Particles& p) {
  const std::size_t n = p.size();
  const Real* x = p.pos[0].data();
  const Real* y = p.pos[1].data();
  const Real* z = p.pos[2].data();
  sortIntoCells(p);
  // Half list: scan the 3x3 (3D grid: 3x3x3) block of cells around each bead, in a fixed order, keeping
  // j > i. The monolayer's x-y scan is its own instantiation: the z loop would cost it ~10 % of this stage.
  start_.resize(n + 1);
  list_.clear();
  if (nz_ == 1) scanCells<false>(x, y, z, n);
  else scanCells<true>(x, y, z, n);
  start_[n] = static_cast<int>(list_.size());
  owner_.resize(list_.size());
  for (std::size_t i = 0; i < n; ++i)
    std::fill(owner_.begin() + start_[i], owner_.begin() + start_[i + 1], static_cast<int>(i));
  // Partner lists: for each bead, the slots whose second bead it is, filled in slot order.
  partnerStart_.assign(n + 1, 0);
  for (const int j : list_) ++partnerStart_[j + 1];
  for (std::size_t i = 0; i < n; ++i) partnerStart_[i + 1] += partnerStart_[i];
  partnerSlots_.resize(list_.size());
  partnerFill_.assign(partnerStart_.begin(), partnerStart_.end() - 1);
  for (std::size_t k = 0; k < list_.size(); ++k) partnerSlots_[partnerFill_[list_[k]]++] = static_cast<int>(k);
  x0_.assign(x, x + n);
  y0_.assign(y, y + n);
  z0_.assign(z, z + n);
  valid_ = true;
  ++builds_;
}

NeighbourState NeighbourList::state() const {
  NeighbourState s;
  s.valid = valid_;
  s.builds = builds_;
  if (valid_) s.positionsAtBuild = {x0_, y0_, z0_};
  return s;
}

void NeighbourList::restore(const Particles& p, const NeighbourState& s) {
  valid_ = false;
  x0_.assign(p.size(), 0);
  y0_.assign(p.size(), 0);
  z0_.assign(p.size(), 0);
  if (s.valid) {
    Particles atBuild = p;
    for (int c = 0; c < 3; ++c)
      atBuild.pos[c].assign(s.positionsAtBuild[c].begin(), s.positionsAtBuild[c].end());
    build(atBuild);
  }
  builds_ = s.builds;
}

}  // namespace saw
