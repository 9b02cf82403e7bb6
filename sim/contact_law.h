// Normal contact laws as small pure functions: overlap and relative velocity in, force out. Each law and
// each damping reading is a unit with its row fields (word, history, LIGGGHTS mapping) and is a row of the
// law table (sim/contact_law_table.h); the kernel is a type chosen once at scene load, so the inner loop
// has no mode switch.
#pragma once

#include <algorithm>
#include <cmath>

#include "sim/contact_params.h"
#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

// Paper eq. (1) with reading C: F = K delta^1.5 + c sqrt(delta) ddelta (Brilliantov form).
struct SqrtDeltaDamping {
  static Real profile(Real sqrtDelta) { return sqrtDelta; }
};
// Tsuji et al. (1992): F = K delta^1.5 + c delta^0.25 ddelta; restitution independent of speed.
struct TsujiDamping {
  static Real profile(Real sqrtDelta) { return std::sqrt(sqrtDelta); }
};

// The four readings of eq. (1)'s damping (scene enum DampingMode); two profiles between them.
struct PaperCalibratedDamping {
  static constexpr DampingMode kId = DampingMode::PaperCalibrated;
  static constexpr const char* kWord = "paper_calibrated";
  static constexpr const char* kLiggghts = "";  // approximated by LIGGGHTS' Hertz damping (liggghts_deck.cpp)
  static constexpr const char* kParams = "damping: c from e at model.calibration_speed";
  using Profile = SqrtDeltaDamping;
};
struct PaperLiteralDamping {
  static constexpr DampingMode kId = DampingMode::PaperLiteral;
  static constexpr const char* kWord = "paper_literal";
  static constexpr const char* kLiggghts = "";
  static constexpr const char* kParams = "damping: gamma_n of the printed ln-e formula";
  using Profile = SqrtDeltaDamping;
};
struct TsujiDampingReading {
  static constexpr DampingMode kId = DampingMode::Tsuji;
  static constexpr const char* kWord = "tsuji";
  static constexpr const char* kLiggghts = "";
  static constexpr const char* kParams = "damping: alpha(e) sqrt(m* K)";
  using Profile = TsujiDamping;
};
struct LiggghtsDampingReading {
  static constexpr DampingMode kId = DampingMode::Liggghts;
  static constexpr const char* kWord = "liggghts";
  static constexpr const char* kLiggghts = "model hertz";
  static constexpr const char* kParams = "damping: 2 sqrt(5/6) |beta| sqrt(2 E* sqrt(R*) m*)";
  using Profile = TsujiDamping;
};

struct NormalContact {
  Real force = 0;          // magnitude along n, >= clampFloor [N]
  Real dissipation = 0;    // power removed by the damping part, (F - F_el) ddelta [W]
  Real elasticEnergy = 0;  // (2/5) K delta^2.5 [J]
};

// overlap > 0; approachSpeed = d(overlap)/dt (positive while approaching); hertz and damping are
// ContactParams' K and c. clampFloor is 0 to forbid attraction (docs/MODEL.md §1.4) or -infinity to allow it.
template <class Damping>
inline NormalContact normalContact(Real overlap, Real approachSpeed, Real hertz, Real damping,
                                   Real clampFloor) {
  const Real s = std::sqrt(overlap);
  const Real elastic = hertz * overlap * s;
  const Real f = std::max(elastic + damping * Damping::profile(s) * approachSpeed, clampFloor);
  return {f, (f - elastic) * approachSpeed, 0.4 * elastic * overlap};
}
template <class Damping>
inline NormalContact normalContact(Real overlap, Real approachSpeed, const ContactParams& p, Real clampFloor) {
  return normalContact<Damping>(overlap, approachSpeed, p.hertz, p.damping, clampFloor);
}

// A normal law declares its row (kId, kWord, kHistory, kLiggghts, kParams), whether model.damping applies
// (kDamped: the kernel is Kernel<Profile>), and its kernel's evaluate() and tangentialStiffness(), the k_t
// that rolling springs scale (LIGGGHTS' kt of the normal model).
template <class Damping>
struct HertzKernel {
  [[gnu::always_inline]] static NormalContact evaluate(Real overlap, Real approachSpeed, const ContactParams& cp,
                                                      Real clampFloor) {
    return normalContact<Damping>(overlap, approachSpeed, cp.hertz, cp.damping, clampFloor);
  }
  // k_t = 8 G* sqrt(R* delta) (LIGGGHTS' Hertz model).
  static Real tangentialStiffness(Real overlap, const ContactParams& cp) {
    return cp.tangentialStiffness * std::sqrt(overlap);
  }
};
// Paper eq. (1): F = K delta^1.5 + c profile(delta) ddelta.
struct HertzLaw {
  static constexpr NormalLaw kId = NormalLaw::Hertz;
  static constexpr const char* kWord = "hertz";
  static constexpr int kHistory = 0;
  static constexpr const char* kLiggghts = "model hertz";
  static constexpr const char* kParams = "hertz K = 4/3 E* sqrt(R*), damping c (model.damping)";
  static constexpr bool kDamped = true;
  template <class Profile>
  using Kernel = HertzKernel<Profile>;
};
// Linear spring-dashpot (LIGGGHTS `model hooke`; Cundall & Strack 1979): F = k_n delta + gamma_n ddelta with
// k_n and gamma_n of contact_params.cpp, so every contact lasts pi / sqrt(k_n/m* - (gamma_n/2m*)^2) and
// rebounds with e. Elastic energy k_n delta^2 / 2.
struct HookeLaw {
  static constexpr NormalLaw kId = NormalLaw::Hooke;
  static constexpr const char* kWord = "hooke";
  static constexpr int kHistory = 0;
  static constexpr const char* kLiggghts = "model hooke";
  static constexpr const char* kParams = "linearStiffness k_n (E*, R*, m*, calibration_speed), linearDamping gamma_n (e)";
  static constexpr bool kDamped = false;
  template <class>
  using Kernel = HookeLaw;
  [[gnu::always_inline]] static NormalContact evaluate(Real overlap, Real approachSpeed, const ContactParams& cp,
                                                      Real clampFloor) {
    const Real elastic = cp.linearStiffness * overlap;
    const Real f = std::max(elastic + cp.linearDamping * approachSpeed, clampFloor);
    return {f, (f - elastic) * approachSpeed, 0.5 * elastic * overlap};
  }
  static Real tangentialStiffness(Real, const ContactParams& cp) { return cp.linearStiffness; }
};

// Haff-Werner (paper eq. 2): F_t = -min(gamma_t |v_t|, mu_d |F_n|) v_t/|v_t|; returns the factor k with
// F_t = -k v_t (k = 0 when v_t = 0), so callers need no division or branch on the direction.
inline Real haffWernerFactor(Real slipSpeedSquared, Real normalForce, Real gammaT, Real muDynamic) {
  const Real cap = muDynamic * std::abs(normalForce);
  // Viscous branch (almost every contact, docs/MODEL.md §1.6) decided without a square root.
  if (gammaT * gammaT * slipSpeedSquared <= cap * cap) return gammaT;
  return cap / std::sqrt(slipSpeedSquared);
}

// Kondic (1999) wall friction with the general rolling force of docs/MODEL.md §1.7 (container frame, wall at
// rest). Inputs are tangential vectors: otherForce (F_o projected), torqueCrossNormal = T_o x n, slip
// velocity u_s of the contact point. relaxTime: the residual slip decays as exp(-t/relaxTime); dt makes it
// deadbeat (Verlet), Gear needs >= ~10 dt (World). Returns the friction force on the bead.
inline Vec3 kondicFriction(const Vec3& otherForceTangential, const Vec3& torqueCrossNormal, const Vec3& slip,
                           Real mass, Real radius, Real normalForce, Real muStatic, Real muDynamic, Real relaxTime) {
  // Force that keeps the contact rolling, plus a term that removes residual slip over relaxTime.
  const Vec3 required = (2.0 / 7.0) * (-otherForceTangential) + (5.0 / (7.0 * radius)) * torqueCrossNormal -
                        (2.0 / 7.0) * mass / relaxTime * slip;
  const Real limit = muStatic * normalForce;
  const Real req2 = required.squaredNorm();
  if (req2 <= limit * limit) return required;
  // Sliding (paper eq. 3): against the slip, or against the required force when there is no slip yet.
  const Real slip2 = slip.squaredNorm();
  const Vec3 dir = slip2 > 1e-24 ? Vec3(-slip / std::sqrt(slip2)) : Vec3(required / std::sqrt(req2));
  return muDynamic * normalForce * dir;
}

}  // namespace saw
