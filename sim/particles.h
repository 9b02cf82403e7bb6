// Bead state as structure-of-arrays (hot: positions, velocities, forces; cold: identity, material).
// Positions are in the container frame [m]; velocities relative to the container [m/s].
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "sim/cache_aligned.h"
#include "sim/real.h"

namespace saw {

struct Particles {
  // Index space: 0 .. size()-1, compacted on removal (swap with the last bead). Indices are not stable
  // names: large scenes are re-sorted spatially at neighbour-list builds (World); `id` is the name.
  std::array<AlignedVector<Real>, 3> pos, vel, force;   // x, y, z components
  std::array<AlignedVector<Real>, 3> omega, torque;     // angular velocity [rad/s], torque [N m]
  AlignedVector<Real> radius, mass, invMass, invInertia;
  AlignedVector<int> species, id;
  // Scratch filled by the force stage, per bead (a pair's diagnostics go whole to its first bead).
  AlignedVector<Real> dissipation;    // power dissipated in this bead's contacts [W]
  AlignedVector<Real> elasticEnergy;  // elastic energy stored in this bead's contacts [J]
  AlignedVector<Real> maxOverlap;     // largest overlap / d of this bead's contacts
  AlignedVector<Real> minStepsPerCollision;  // smallest t_c(v)/dt of contacts that began this step

  std::size_t size() const { return radius.size(); }

  void reserve(std::size_t n);
  // Append a bead at rest; returns its index.
  std::size_t add(int speciesIndex, int beadId, Real r, Real m, const Vec3& p);
  // Remove bead i by moving the last bead into its slot (extra arrays are permuted the same way).
  template <class ExtraFn>
  void removeSwap(std::size_t i, ExtraFn&& extra);
  // Reorder every array: the bead at index order[k] moves to index k (order is a permutation).
  void permute(const std::vector<int>& order);

 private:
  AlignedVector<Real> scratchReal_;  // permute's buffers: grow once, so a re-sort allocates nothing
  AlignedVector<int> scratchInt_;
};

// Applies new[k] = v[order[k]] through a scratch buffer of the same element type.
template <class Vector>
void permuteArray(Vector& v, const std::vector<int>& order, Vector& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[static_cast<std::size_t>(order[k])];
  v.swap(scratch);
}

template <class ExtraFn>
void Particles::removeSwap(std::size_t i, ExtraFn&& extra) {
  const std::size_t last = size() - 1;
  auto mv = [&](auto& v) {
    v[i] = v[last];
    v.pop_back();
  };
  for (int c = 0; c < 3; ++c) {
    mv(pos[c]); mv(vel[c]); mv(force[c]); mv(omega[c]); mv(torque[c]);
  }
  mv(radius); mv(mass); mv(invMass); mv(invInertia); mv(species); mv(id);
  mv(dissipation); mv(elasticEnergy); mv(maxOverlap); mv(minStepsPerCollision);
  extra(i, last);
}

}  // namespace saw
