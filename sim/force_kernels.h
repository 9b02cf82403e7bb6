// Helpers shared by the two force passes (pair_forces.cpp, wall_forces.cpp): component loads and stores
// for the kernel the scene chose, and the dispatch from ForceKernelChoice to a compiled kernel. Internal to
// sim/: include it only from the force passes.
//
// The laws a kernel is compiled for are the rows of the law table (sim/contact_law_table.h), fixed at scene
// load: the dispatch walks the table's lists, so a new law is one unit and one row there, and a scene that
// does not use a law runs none of its code.
#pragma once

#include <array>
#include <cstddef>
#include <utility>

#include "sim/contact_law_table.h"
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

// f(std::integral_constant<int, r>{}) for r = 0 .. N-1, unrolled in the source: loops over a law's history
// reals inside a vectorized contact loop must not be loops.
template <int N, class F>
[[gnu::always_inline]] inline void forEachReal(F&& f) {
  [&]<int... r>(std::integer_sequence<int, r...>) __attribute__((always_inline)) {
    (f(std::integral_constant<int, r>{}), ...);
  }(std::make_integer_sequence<int, N>{});
}

// The wall kernel of a wall row of the table (sim/wall_laws.h specialises it).
template <class Row>
struct WallKernelOf;
struct FrictionlessWallLaw;

// Calls fn.template operator()<L>() with the law L of `list` whose kId is id (one law matches: the table
// gives each enumerator one row).
template <class... L, class E, class Fn>
[[gnu::always_inline]] inline void pick(LawList<L...>, E id, Fn&& fn) {
  (void)((L::kId == id ? (fn.template operator()<L>(), true) : false) || ...);
}

// A tangential or wall row that fits the normal row N (the scene checks refuse the others).
template <class N, class T>
constexpr bool fits = T::kNormal == kAnyNormal || T::kNormal == static_cast<int>(N::kId);

// Runs fn.template operator()<kSlab, Normal, Tangential, Rolling>() with the kernels of the laws the scene
// chose: Normal the normal law's kernel (Hertz with the damping reading's profile, or Hooke); Tangential the
// pair law (kWalls false) or the wall law's kernel (kWalls true), FrictionlessLaw / FrictionlessWallLaw when
// the scene has no friction; Rolling the rolling law.
template <bool kWalls, class Fn>
void dispatch(const ForceKernelChoice& c, Fn&& fn) {
  auto rolling = [&]<bool kSlab, class Normal, class Tangential>() {
    pick(RollingLaws{}, c.rolling, [&]<class Rolling>() { fn.template operator()<kSlab, Normal, Tangential, Rolling>(); });
  };
  auto tangential = [&]<bool kSlab, class NormalRow, class Normal>() {
    if constexpr (kWalls) {
      if (!c.friction) return fn.template operator()<kSlab, Normal, FrictionlessWallLaw, NoRollingLaw>();
      pick(WallLaws{}, c.wallTangential, [&]<class Row>() {
        if constexpr (fits<NormalRow, Row>) rolling.template operator()<kSlab, Normal, typename WallKernelOf<Row>::type>();
      });
    } else {
      if (!c.friction) return fn.template operator()<kSlab, Normal, FrictionlessLaw, NoRollingLaw>();
      pick(TangentialLaws{}, c.tangential, [&]<class Law>() {
        if constexpr (fits<NormalRow, Law>) rolling.template operator()<kSlab, Normal, Law>();
      });
    }
  };
  auto normal = [&]<bool kSlab>() {
    pick(NormalLaws{}, c.normal, [&]<class Row>() {
      if constexpr (Row::kDamped)
        pick(DampingReadings{}, c.damping, [&]<class Reading>() {
          tangential.template operator()<kSlab, Row, typename Row::template Kernel<typename Reading::Profile>>();
        });
      else
        tangential.template operator()<kSlab, Row, typename Row::template Kernel<void>>();
    });
  };
  if (c.slab)
    normal.template operator()<true>();
  else
    normal.template operator()<false>();
}

}  // namespace saw::force_detail
