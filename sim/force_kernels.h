// Helpers shared by the two force passes (pair_forces.cpp, wall_forces.cpp): component loads and stores
// for the kernel the scene chose, and the dispatch from ForceKernelChoice to a compiled kernel. Internal to
// sim/: include it only from the force passes.
//
// The laws a kernel is compiled for are types (sim/contact_law.h, tangential_laws.h, rolling_laws.h), fixed
// at scene load: a new law is one unit there and one line in the dispatch below, and a scene that does not
// use a law runs none of its code.
#pragma once

#include <array>
#include <cstddef>

#include "sim/contact_law.h"
#include "sim/forces.h"
#include "sim/rolling_laws.h"
#include "sim/tangential_laws.h"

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

// The wall tangential laws (sim/wall_forces.cpp): Kondic's rolling/sliding law or the Mindlin spring.
struct KondicWallLaw {
  static constexpr bool kNeedsRotation = true;
  static constexpr bool kHistory = false;
};
struct MindlinWallLaw {
  static constexpr bool kNeedsRotation = true;
  static constexpr bool kHistory = true;
};
struct FrictionlessWallLaw {
  static constexpr bool kNeedsRotation = false;
  static constexpr bool kHistory = false;
};

// Runs fn.template operator()<kSlab, Damping, Tangential, Rolling>() with the laws the scene chose; the
// tangential laws are those of `pairs` (TangentialLaw -> FrictionlessLaw, HaffWernerLaw, MindlinLaw) or of the
// walls (WallTangentialLaw -> FrictionlessWallLaw, KondicWallLaw, MindlinWallLaw).
template <bool kWalls, class Fn>
void dispatch(const ForceKernelChoice& c, Fn&& fn) {
  auto rolling = [&]<bool kSlab, class Damping, class Tangential>() {
    if (c.rolling == RollingLaw::ConstantTorque)
      fn.template operator()<kSlab, Damping, Tangential, ConstantTorqueRollingLaw>();
    else
      fn.template operator()<kSlab, Damping, Tangential, NoRollingLaw>();
  };
  auto tangential = [&]<bool kSlab, class Damping>() {
    if constexpr (kWalls) {
      if (!c.friction)
        fn.template operator()<kSlab, Damping, FrictionlessWallLaw, NoRollingLaw>();
      else if (c.wallTangential == WallTangentialLaw::Mindlin)
        rolling.template operator()<kSlab, Damping, MindlinWallLaw>();
      else
        rolling.template operator()<kSlab, Damping, KondicWallLaw>();
    } else {
      if (!c.friction)
        fn.template operator()<kSlab, Damping, FrictionlessLaw, NoRollingLaw>();
      else if (c.tangential == TangentialLaw::Mindlin)
        rolling.template operator()<kSlab, Damping, MindlinLaw>();
      else
        rolling.template operator()<kSlab, Damping, HaffWernerLaw>();
    }
  };
  auto damping = [&]<bool kSlab>() {
    if (c.tsuji)
      tangential.template operator()<kSlab, TsujiDamping>();
    else
      tangential.template operator()<kSlab, SqrtDeltaDamping>();
  };
  if (c.slab)
    damping.template operator()<true>();
  else
    damping.template operator()<false>();
}

}  // namespace saw::force_detail
