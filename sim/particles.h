// Bead state as structure-of-arrays (hot: positions, velocities, forces; cold: identity, material).
// Positions are in the container frame [m]; velocities relative to the container [m/s].
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "sim/bead_arrays.h"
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

  // Every array, once (sim/bead_arrays.h): fn(array, entries per bead, a new bead's value).
  template <class Fn>
  void forEachBeadArray(Fn&& fn) {
    constexpr Real kNone = std::numeric_limits<Real>::infinity();  // no collision began yet
    for (int c = 0; c < 3; ++c) {
      fn(pos[c], 1, Real(0)); fn(vel[c], 1, Real(0)); fn(force[c], 1, Real(0));
      fn(omega[c], 1, Real(0)); fn(torque[c], 1, Real(0));
    }
    fn(radius, 1, Real(0)); fn(mass, 1, Real(0)); fn(invMass, 1, Real(0)); fn(invInertia, 1, Real(0));
    fn(species, 1, 0); fn(id, 1, 0);
    fn(dissipation, 1, Real(0)); fn(elasticEnergy, 1, Real(0)); fn(maxOverlap, 1, Real(0));
    fn(minStepsPerCollision, 1, kNone);
  }
  // The state's field list (sim/sim_state.h): the same arrays in the same order.
  template <class A>
  void visit(A& a) {
    forEachBeadArray([&](auto& v, std::size_t, auto) { a.beadArray(v); });
  }

  void reserve(std::size_t n);
  // Append a bead at rest; returns its index. The other owners of per-bead arrays append theirs (World).
  std::size_t add(int speciesIndex, int beadId, Real r, Real m, const Vec3& p);
  // Give the bead at index i (already appended) its identity and material, at rest at p.
  void place(std::size_t i, int speciesIndex, int beadId, Real r, Real m, const Vec3& p);
  // Remove bead i by moving the last bead into its slot (extra arrays are permuted the same way).
  template <class ExtraFn>
  void removeSwap(std::size_t i, ExtraFn&& extra) {
    const std::size_t last = size() - 1;
    forEachBeadArray(RemoveBeadBySwap{i, last});
    extra(i, last);
  }
  // Reorder every array: the bead at index order[k] moves to index k (order is a permutation).
  void permute(const std::vector<int>& order) { forEachBeadArray(permute_.by(order)); }

 private:
  PermuteBeads permute_;  // its buffers grow once, so a re-sort allocates nothing
};

}  // namespace saw
