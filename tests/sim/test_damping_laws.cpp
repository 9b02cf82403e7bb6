// T12 (docs/MODEL.md §3): the dimensionless collision of sim/restitution_calibration, which calibrates every
// pair's damping at scene load, against the closed forms and the tables of docs/MODEL.md §1.4.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/restitution_calibration.h"

namespace saw {
namespace {

// e(beta*) without the clamp for the tabulated beta* (restitution_tables.out): 0.700 / 0.780 / 0.870,
// +-1e-4 (docs/MODEL.md §3 T12). The 5-digit beta* alone moves e by ~1e-5.
TEST(T12DampingLaws, SqrtDeltaBetaStar) {
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::SqrtDelta, 0.31807, false).restitution, 0.700, 1e-4);
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::SqrtDelta, 0.22003, false).restitution, 0.780, 1e-4);
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::SqrtDelta, 0.12229, false).restitution, 0.870, 1e-4);
  // And the inverse: the calibration returns beta* (5 digits, so 1e-5 absolute).
  EXPECT_NEAR(calibrateBeta(CollisionLaw::SqrtDelta, 0.70, false), 0.31807, 1e-5);
  EXPECT_NEAR(calibrateBeta(CollisionLaw::SqrtDelta, 0.87, false), 0.12229, 1e-5);
  EXPECT_NEAR(calibrateBeta(CollisionLaw::SqrtDelta, std::sqrt(0.70 * 0.87), false), 0.21958, 1e-5);
  // e = 1 needs no damping (the elastic tests rely on it).
  EXPECT_EQ(calibrateBeta(CollisionLaw::SqrtDelta, 1.0, true), 0);
  EXPECT_EQ(calibrateBeta(CollisionLaw::Tsuji, 1.0, false), 0);
}

// Clamped values for the unclamped beta* (docs/MODEL.md §1.4): sqrt-delta 0.709 / 0.784 / 0.871; given to
// three digits, so +-5e-4.
TEST(T12DampingLaws, ClampRaisesRestitution) {
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::SqrtDelta, 0.31807, true).restitution, 0.709, 5e-4);
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::SqrtDelta, 0.22003, true).restitution, 0.784, 5e-4);
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::SqrtDelta, 0.12229, true).restitution, 0.871, 5e-4);
  // The clamped calibration hits its target (bisection to 1e-12 in beta).
  for (Real e : {0.70, 0.87}) {
    const Real b = calibrateBeta(CollisionLaw::SqrtDelta, e, true);
    EXPECT_NEAR(simulateUnitCollision(CollisionLaw::SqrtDelta, b, true).restitution, e, 1e-6);
  }
}

// Tsuji alpha = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2): 0.25225 / 0.17629 / 0.09902 (docs/MODEL.md §1.4), and
// it reproduces e within 1e-4 (§3 T12; docs/MODEL.md §1.4 reports 1e-5). Clamped: 0.718 / 0.790 / 0.873.
TEST(T12DampingLaws, TsujiAlpha) {
  EXPECT_NEAR(tsujiAlpha(0.70), 0.25225, 1e-5);
  EXPECT_NEAR(tsujiAlpha(0.78), 0.17629, 1e-5);
  EXPECT_NEAR(tsujiAlpha(0.87), 0.09902, 1e-5);
  for (Real e : {0.5, 0.70, 0.78, 0.87, 0.95})
    EXPECT_NEAR(simulateUnitCollision(CollisionLaw::Tsuji, tsujiAlpha(e), false).restitution, e, 1e-4) << e;
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::Tsuji, tsujiAlpha(0.70), true).restitution, 0.71820, 5e-4);
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::Tsuji, tsujiAlpha(0.78), true).restitution, 0.78980, 5e-4);
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::Tsuji, tsujiAlpha(0.87), true).restitution, 0.87342, 5e-4);
}

// Linear spring-dashpot: the paper's gamma_n formula is exact, e = exp(-pi zeta/sqrt(1 - zeta^2)) with
// beta = 2 zeta, +-1e-5 when the force may turn attractive; clamped it gives 0.718 for e = 0.7
// (docs/MODEL.md §1.4, Schwager & Poeschel 2007), given to 3 digits: +-5e-4. Contact time pi/sqrt(1 - zeta^2).
TEST(T12DampingLaws, LinearDashpot) {
  for (Real e : {0.70, 0.78, 0.87}) {
    const Real l = std::log(e), zeta = -l / std::sqrt(l * l + kPi * kPi);
    const CollisionOutcome c = simulateUnitCollision(CollisionLaw::Linear, 2 * zeta, false);
    EXPECT_NEAR(c.restitution, e, 1e-5) << e;
    EXPECT_NEAR(c.contactTime, kPi / std::sqrt(1 - zeta * zeta), 1e-4) << e;
  }
  const Real l = std::log(0.7), zeta = -l / std::sqrt(l * l + kPi * kPi);
  EXPECT_NEAR(simulateUnitCollision(CollisionLaw::Linear, 2 * zeta, true).restitution, 0.718, 5e-4);
}

// Small damping: 1 - e = 1.1534 beta + O(beta^2) (docs/MODEL.md §1.4). At beta = 1e-3 the O(beta^2) term
// shifts (1 - e)/beta by ~1e-3 and the integrator's |de| < 1e-6 by <= 1e-3: tolerance 2e-3. At
// beta = 1e-4 the integrator term dominates (<= 1e-2), and the slope must approach 1.1534.
TEST(T12DampingLaws, SmallBetaSlope) {
  const Real s3 = (1 - simulateUnitCollision(CollisionLaw::SqrtDelta, 1e-3, false).restitution) / 1e-3;
  const Real s4 = (1 - simulateUnitCollision(CollisionLaw::SqrtDelta, 1e-4, false).restitution) / 1e-4;
  EXPECT_NEAR(s3, 1.1534, 2e-3);
  EXPECT_NEAR(s4, 1.1534, 1e-2);
  EXPECT_LT(std::abs(s4 - 1.1534), std::abs(s3 - 1.1534) + 1e-4);
}

// Elastic Hertz in units of (m v^2/K)^(2/5): tau_c = 3.218065 (docs/MODEL.md §2.4) and xi_max = (5/4)^(2/5);
// the damped ratios of docs/MODEL.md §1.4 (sqrt-delta, unclamped): t_c 1.0434 / 1.0151, xi_max 0.8753 /
// 0.9472 for e = 0.70 / 0.87 (restitution_tables.out, 4 digits: +-2e-4).
TEST(T12DampingLaws, ContactTimeAndOverlap) {
  const CollisionOutcome el = simulateUnitCollision(CollisionLaw::SqrtDelta, 0, false);
  EXPECT_NEAR(el.restitution, 1, 1e-6);
  EXPECT_NEAR(el.contactTime, 3.218065, 1e-4);
  EXPECT_NEAR(el.maxOverlap, std::pow(1.25, 0.4), 1e-6);
  const CollisionOutcome a = simulateUnitCollision(CollisionLaw::SqrtDelta, 0.31807, false);
  const CollisionOutcome b = simulateUnitCollision(CollisionLaw::SqrtDelta, 0.12229, false);
  EXPECT_NEAR(a.contactTime / el.contactTime, 1.0434, 2e-4);
  EXPECT_NEAR(a.maxOverlap / el.maxOverlap, 0.8753, 2e-4);
  EXPECT_NEAR(b.contactTime / el.contactTime, 1.0151, 2e-4);
  EXPECT_NEAR(b.maxOverlap / el.maxOverlap, 0.9472, 2e-4);
}

}  // namespace
}  // namespace saw
