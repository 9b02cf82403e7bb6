// Tangential contact laws, one unit each (docs/MODEL.md §1.6 and "Contact laws"), each a row of the law
// table (sim/contact_law_table.h). A law declares
//   kId, kWord     the scene enumerator and word (model.tangential, model.wall_tangential);
//   kHistory       Reals of memory it keeps per contact (sim/contact_history.h), read and written by the
//                  law through its own slice `history` (kHistory reals, at the offset the kernel gives it);
//   kNeedsRotation whether the bead spins are integrated and enter the contact-point slip;
//   kNormal        the normal law its stiffness comes from (kAnyNormal: none);
//   kLiggghts      its LIGGGHTS `tangential` word; kParams, the ContactParams it reads;
//   evaluate(in, params, gammaT, dt, history) -> the tangential force on the first body,
// and is picked once at scene load (sim/force_kernels.h), so a scene pays only for the law it uses. The
// same units serve bead pairs (sim/pair_forces.cpp) and, for the spring laws, bead-wall contacts
// (sim/wall_laws.h). They are written in components, so the pair pass's loop over contacts vectorizes.
#pragma once

#include <cmath>

#include "sim/contact_law.h"
#include "sim/contact_params.h"
#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

struct TangentialInput {
  Real nx, ny, nz;   // unit normal, from the second body to the first
  Real tx, ty, tz;   // tangential slip velocity of the contact point, first body relative to second [m/s]
  Real vt2;          // tx^2 + ty^2 + tz^2 [m^2/s^2]
  Real overlap;      // [m], > 0
  Real normalForce;  // the normal law's force [N]
};

struct TangentialForce {
  Real fx, fy, fz;   // on the first body [N]
  Real dissipation;  // power removed [W]
  Real elastic;      // energy stored in the spring [J]
  bool active;       // false: no tangential force at all (the caller leaves the normal force untouched)
};

// The normal law a tangential law needs, or none (rows of contact_law_table.h).
constexpr int kAnyNormal = -1;

// No tangential force and no rotation (every friction coefficient and gamma_t zero).
// Not a scene word: the kernel of a scene without friction.
struct FrictionlessLaw {
  static constexpr int kHistory = 0;
  static constexpr bool kNeedsRotation = false;
  [[gnu::always_inline]] static TangentialForce evaluate(const TangentialInput&, const ContactParams&, Real, Real,
                                                        Real*) {
    return {0, 0, 0, 0, 0, false};
  }
};

// Haff & Werner (paper eq. 2): viscous gamma_t v_t capped by mu_d |F_n|; memoryless. Inlined by force, as
// Mindlin below: left a call, the paper's pair contact loop is not vectorized (its bench 3-8 % slower).
struct HaffWernerLaw {
  static constexpr TangentialLaw kId = TangentialLaw::HaffWerner;
  static constexpr const char* kWord = "haff_werner";
  static constexpr int kHistory = 0;
  static constexpr bool kNeedsRotation = true;
  static constexpr int kNormal = kAnyNormal;
  static constexpr const char* kLiggghts = "";  // approximated by `tangential history` (liggghts_deck.cpp)
  static constexpr const char* kParams = "muDynamic, friction.tangential_damping gamma_t";
  [[gnu::always_inline]] static TangentialForce evaluate(const TangentialInput& in, const ContactParams& cp,
                                                        Real gammaT, Real, Real*) {
    const Real k = haffWernerFactor(in.vt2, in.normalForce, gammaT, cp.muDynamic);
    const bool slips = in.vt2 > 0;
    return {-k * in.tx, -k * in.ty, -k * in.tz, slips ? k * in.vt2 : Real(0), 0, slips};
  }
};

// A tangential spring with Coulomb's limit, the body of Mindlin's and Cundall-Strack's laws: the spring s
// (history[0..3), the first body's tangential displacement relative to the second [m]) advanced by this
// step's slip and rotated into the current contact plane, then F = -k_t s - gamma_t v_t capped at mu |F_n|.
[[gnu::always_inline]] inline TangentialForce springWithCoulombLimit(const TangentialInput& in, Real kt, Real gt,
                                                                     Real mu, Real dt, Real* history) {
  // The slip of this step, then the spring rotated into the current contact plane: its normal part
  // projected out and its length kept (LAMMPS granular; LIGGGHTS 3.x only projects, which differs at
  // second order in the plane's rotation per step).
  Real sx = history[0] + in.tx * dt, sy = history[1] + in.ty * dt, sz = history[2] + in.tz * dt;
  const Real length2 = sx * sx + sy * sy + sz * sz;
  const Real sn = sx * in.nx + sy * in.ny + sz * in.nz;
  sx -= sn * in.nx;
  sy -= sn * in.ny;
  sz -= sn * in.nz;
  const Real projected2 = sx * sx + sy * sy + sz * sz;
  const Real keep = projected2 > 0 ? std::sqrt(length2 / projected2) : Real(1);
  sx *= keep;
  sy *= keep;
  sz *= keep;
  // Spring plus damping at the current stiffness, and Coulomb's limit on their sum; at the limit the spring
  // carries the whole limited force, s = -F_t / k_t, as LIGGGHTS rescales it. (LIGGGHTS 3.x tests the spring
  // part alone and adds the damping on top while sticking, so its force can exceed mu |F_n| by gamma_t |v_t|;
  // LAMMPS' gran/hertz/history keeps the damping out of the rescaled spring, which reverses the force at the
  // start of a fast sliding contact.)
  Real fx = -kt * sx - gt * in.tx, fy = -kt * sy - gt * in.ty, fz = -kt * sz - gt * in.tz;
  const Real force2 = fx * fx + fy * fy + fz * fz;
  const Real cap = mu * std::abs(in.normalForce);
  const bool slides = force2 > cap * cap;
  const Real ratio = slides ? cap / std::sqrt(force2) : Real(1);
  fx *= ratio;
  fy *= ratio;
  fz *= ratio;
  const Real invKt = kt > 0 ? 1 / kt : Real(0);
  sx = slides ? -fx * invKt : sx;
  sy = slides ? -fy * invKt : sy;
  sz = slides ? -fz * invKt : sz;
  // Sticking, only the damping dissipates (the spring is conservative at a fixed overlap); sliding, the
  // friction force's power.
  const Real dissipation = slides ? -(fx * in.tx + fy * in.ty + fz * in.tz) : gt * in.vt2;
  history[0] = sx;
  history[1] = sy;
  history[2] = sz;
  return {fx, fy, fz, dissipation, 0.5 * kt * (sx * sx + sy * sy + sz * sz), true};
}

// Hertz-Mindlin with a tangential spring (Mindlin 1949; Mindlin & Deresiewicz 1953, no-slip limit), as
// LIGGGHTS' `tangential history` with `model hertz`: k_t = 8 G* sqrt(R* delta),
// gamma_t = 2 sqrt(5/6) |beta| sqrt(k_t m*) = c_t delta^(1/4). Inlined by force: left to itself GCC keeps it a
// call in the pair pass's contact loop when a rolling law is inlined there too, and the loop is then not
// vectorized.
struct MindlinLaw {
  static constexpr TangentialLaw kId = TangentialLaw::Mindlin;
  static constexpr WallTangentialLaw kWallId = WallTangentialLaw::Mindlin;
  static constexpr const char* kWord = "mindlin";
  static constexpr int kHistory = 3;
  static constexpr bool kNeedsRotation = true;
  static constexpr int kNormal = static_cast<int>(NormalLaw::Hertz);
  static constexpr const char* kLiggghts = "tangential history";
  static constexpr const char* kParams = "tangentialStiffness 8 G* sqrt(R*), tangentialDampingCoef, muDynamic";
  [[gnu::always_inline]] static TangentialForce evaluate(const TangentialInput& in, const ContactParams& cp, Real,
                                                        Real dt, Real* history) {
    const Real root = std::sqrt(in.overlap);
    const Real kt = cp.tangentialStiffness * root;
    const Real gt = cp.tangentialDampingCoef * std::sqrt(root);
    return springWithCoulombLimit(in, kt, gt, cp.muDynamic, dt, history);
  }
};

// Cundall & Strack (1979) with the Hooke normal law, as LIGGGHTS' `model hooke tangential history`: a
// tangential spring of the constant stiffness k_t = k_n and damping gamma_t = gamma_n, limited by
// mu |F_n| (the spring rotated and rescaled as Mindlin's).
struct CundallStrackLaw {
  static constexpr TangentialLaw kId = TangentialLaw::CundallStrack;
  static constexpr WallTangentialLaw kWallId = WallTangentialLaw::CundallStrack;
  static constexpr const char* kWord = "cundall_strack";
  static constexpr int kHistory = 3;
  static constexpr bool kNeedsRotation = true;
  static constexpr int kNormal = static_cast<int>(NormalLaw::Hooke);
  static constexpr const char* kLiggghts = "tangential history";
  static constexpr const char* kParams = "linearStiffness k_t = k_n, linearDamping gamma_t = gamma_n, muDynamic";
  [[gnu::always_inline]] static TangentialForce evaluate(const TangentialInput& in, const ContactParams& cp, Real,
                                                        Real dt, Real* history) {
    return springWithCoulombLimit(in, cp.linearStiffness, cp.linearDamping, cp.muDynamic, dt, history);
  }
};

}  // namespace saw
