// One dimensionless binary collision, integrated with a tiny step, to relate a damping constant to the
// coefficient of restitution it produces (docs/MODEL.md §1.4, test T12). Used at scene load to calibrate
// the damping of every pair, so that the clamp F_n >= 0 is included in the calibration.
#pragma once

#include "sim/real.h"

namespace saw {

// Dimensionless overlap xi(tau) obeys xi'' = -F(xi, xi'), xi(0) = 0, xi'(0) = 1, with
//   SqrtDelta (eq. 1, Brilliantov):  F = xi^1.5 + beta xi^0.5 xi'
//   Tsuji:                           F = xi^1.5 + beta xi^0.25 xi'
//   Linear spring-dashpot:           F = xi + beta xi'           (beta = 2 zeta)
enum class CollisionLaw { SqrtDelta, Tsuji, Linear };

struct CollisionOutcome {
  Real restitution = 0;    // -xi'(end)
  Real contactTime = 0;    // tau at the end of contact
  Real maxOverlap = 0;     // max xi
};

CollisionOutcome simulateUnitCollision(CollisionLaw law, Real beta, bool clampAttractive);

// The beta that gives restitution e (bisection on simulateUnitCollision; e in (0, 1]).
Real calibrateBeta(CollisionLaw law, Real e, bool clampAttractive);

// Tsuji's closed form alpha(e) = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2), exact without the clamp.
Real tsujiAlpha(Real e);

// Elastic Hertz contact duration in units of (m/K)^(2/5) v^(-1/5): tau_c = 3.218065...
constexpr Real kHertzUnitContactTime = 3.2180652;

}  // namespace saw
