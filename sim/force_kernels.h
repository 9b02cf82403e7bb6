// Helpers shared by the two force passes (pair_forces.cpp, wall_forces.cpp): component loads and stores
// for the kernel the scene chose, and the dispatch from ForceKernelChoice to a compiled kernel. Internal to
// sim/: include it only from the force passes.
#pragma once

#include <array>
#include <cstddef>

#include "sim/contact_law.h"
#include "sim/forces.h"

namespace saw::force_detail {

template <bool kSlab>
inline Vec3 load(const std::array<AlignedVector<Real>, 3>& a, std::size_t i) {
  if constexpr (kSlab) return {a[0][i], a[1][i], a[2][i]};
  return {a[0][i], a[1][i], 0};
}

template <bool kSlab, bool kFriction>
inline Vec3 loadOmega(const Particles& p, std::size_t i) {
  if constexpr (!kFriction) return Vec3::Zero();
  if constexpr (kSlab) return {p.omega[0][i], p.omega[1][i], p.omega[2][i]};
  return {0, 0, p.omega[2][i]};
}

template <bool kSlab, bool kFriction>
inline void store(Particles& p, std::size_t i, const Vec3& f, const Vec3& torque) {
  p.force[0][i] = f.x();
  p.force[1][i] = f.y();
  if constexpr (kSlab) p.force[2][i] = f.z();
  if constexpr (kFriction) {
    if constexpr (kSlab) {
      p.torque[0][i] = torque.x();
      p.torque[1][i] = torque.y();
    }
    p.torque[2][i] = torque.z();
  }
}

// Runs fn.template operator()<kSlab, kFriction, Damping>() for the kernel the scene chose.
template <class Fn>
void dispatch(const ForceKernelChoice& c, Fn&& fn) {
  auto damping = [&]<bool kSlab, bool kFriction>() {
    if (c.tsuji)
      fn.template operator()<kSlab, kFriction, TsujiDamping>();
    else
      fn.template operator()<kSlab, kFriction, SqrtDeltaDamping>();
  };
  if (c.slab) {
    if (c.friction) damping.template operator()<true, true>();
    else damping.template operator()<true, false>();
  } else {
    if (c.friction) damping.template operator()<false, true>();
    else damping.template operator()<false, false>();
  }
}

}  // namespace saw::force_detail
