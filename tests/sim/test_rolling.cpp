// Rolling resistance, LIGGGHTS' constant directional torque (`rolling_friction cdt`; Ai et al. 2011,
// model A), through World: a sphere rolling on a flat floor stops at the distance the constant torque
// predicts, with either wall tangential law.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kSteel;

constexpr Real kG = 9.81;

struct Stop {
  Real distance = 0, time = 0;
};

// A steel bead rolling at v0 (omega = -v0/R) on the flat floor, rolling torque mu_r R m g. Followed until
// its velocity first reaches zero.
Stop rollToRest(WallTangentialLaw law, Real muR, Real v0, Integrator integ, Real until) {
  Scene s = test::flatFloorScene();
  s.model.rolling = RollingLaw::ConstantTorque;
  s.model.rollingFriction = muR;
  s.model.wallTangential = law;
  s.solver.integrator = integ;
  s.solver.dt = 1e-6;
  World w(s, InitialFill::Empty);
  const Real R = s.species[kSteel].diameter / 2, x0 = 0.05;
  const Real overlap = std::pow(test::massOf(s.species[kSteel]) * kG / test::hertzWall(s, kSteel).K, 2.0 / 3.0);
  w.addBead(kSteel, Vec3(x0, R - overlap, s.container.gap / 2), Vec3(v0, 0, 0), Vec3(0, 0, -v0 / R));
  const auto& p = w.particles();
  // Stopped: below 1e-3 v0 (the constant torque then chatters about omega = 0, LIGGGHTS' cdt does too).
  while (p.vel[0][0] > 1e-3 * v0 && w.time() < until) w.step();
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  return {p.pos[0][0] - x0, w.time()};
}

// Rolling without slip under the torque M = mu_r R N: m a = F, I alpha = R F - M, a = -R alpha, so
// a = -5/7 mu_r g, the stop after t = 7 v0 / (5 mu_r g) at s = 7 v0^2 / (10 mu_r g). The lever arm is R,
// not R - delta (the torque law uses R* = R, the wall contact's arm is R): exact up to the stop's
// detection at 1e-3 v0 (1e-3 of t, 1e-6 of s) and, with Mindlin at the wall, the stuck spring's
// compliance (its tangential oscillation, ~1e-4 of v): 2e-3 for t, 1e-3 for s.
TEST(RollingCdt, StopsAtThePredictedDistance) {
  const Real muR = 0.1, v0 = 0.1;
  const Real distance = 7 * v0 * v0 / (10 * muR * kG), time = 7 * v0 / (5 * muR * kG);
  for (Integrator integ : test::heavyIntegrators())
    for (WallTangentialLaw law : {WallTangentialLaw::Kondic, WallTangentialLaw::Mindlin}) {
      SCOPED_TRACE(::testing::Message() << test::name(integ) << (law == WallTangentialLaw::Kondic ? " kondic" : " mindlin"));
      const Stop r = rollToRest(law, muR, v0, integ, 2 * time);
      test::record(std::string("Rolling_cdt_") + test::name(integ) + "_distance_over_expected", r.distance / distance);
      EXPECT_NEAR(r.distance, distance, 1e-3 * distance);
      EXPECT_NEAR(r.time, time, 2e-3 * time);
    }
}

// Without rolling resistance the same bead keeps rolling: the stop above is the torque's doing.
TEST(RollingCdt, NoneKeepsRolling) {
  const Real stopWithTorque = 7 * 0.1 / (5 * 0.1 * kG);
  const Stop r = rollToRest(WallTangentialLaw::Kondic, 0, 0.1, Integrator::Gear5, 2 * stopWithTorque);
  EXPECT_GE(r.time, 2 * stopWithTorque - 1e-9);
}

}  // namespace
}  // namespace saw
