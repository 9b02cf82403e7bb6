// Rolling resistance through World and through its production units: LIGGGHTS' constant directional torque
// (`rolling_friction cdt`; Ai et al. 2011, model A): a sphere rolling on a flat floor stops at the distance
// the constant torque predicts, with either wall tangential law; and the elastic-plastic rolling spring
// (`rolling_friction epsd2`; Iwashita & Oda 1998): its torque-angle loop, a sphere at rest on an incline
// below the rolling-friction angle (tan theta <= mu_r) that stays there, and rolls with no rolling law or
// above the angle, at a = 5/7 g (sin theta - mu_r cos theta).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/contact_params.h"
#include "sim/rolling_laws.h"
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

// --- epsd2 ------------------------------------------------------------------------------------------

struct TorqueLoop {
  Real maxLinearError = 0;  // max |M + k_r theta| / (k_r A) while no rolling slip has happened
  Real work = 0;            // -integral M dtheta over the loop [J]
  Real maxTorque = 0;
};

// Imposes the relative rotation theta(t) = A sin(2 pi t / T) about z (contact normal y) at a fixed normal
// force and k_t, through Epsd2RollingLaw::evaluate, and integrates the work the contact takes.
TorqueLoop epsd2Loop(const ContactParams& cp, Real normalForce, Real kt, Real amplitude, int cycles, int steps) {
  const Real period = 1e-3, dt = period / steps;
  const Real kr = kt * cp.effRadius * cp.effRadius;
  TorqueLoop r;
  Real history[3] = {0, 0, 0};
  Real theta = 0, previous = 0;
  bool slipped = false;
  for (int k = 0; k < cycles * steps; ++k) {
    const Real next = amplitude * std::sin(2 * kPi * (k + 1) / steps);
    const Real w = (next - theta) / dt;
    const RollingTorque m = Epsd2RollingLaw::evaluate({0, 1, 0, 0, 0, w, normalForce, kt, dt}, cp, history);
    slipped = slipped || std::abs(m.mz) >= cp.rollingResistance * normalForce * (1 - 1e-12);
    if (!slipped) r.maxLinearError = std::max(r.maxLinearError, std::abs(m.mz + kr * next) / (kr * amplitude));
    r.work -= 0.5 * (previous + m.mz) * (next - theta);  // trapezoids: exact for a linear spring
    previous = m.mz;
    r.maxTorque = std::max(r.maxTorque, std::abs(m.mz));
    theta = next;
  }
  return r;
}

ContactParams epsd2Pair(Real muR) {
  Scene s = paperDefaultScene();
  s.model.rolling = RollingLaw::Epsd2;
  s.model.rollingFriction = muR;
  return buildContactTable(s).of(kSteel, kSteel);
}

// Below the limit the rolling spring is linear, M = -k_r theta with k_r = k_t R*^2 (R* = d/4 for two steel
// beads), and a closed loop returns its energy (1e-9 of the peak: the spring is a running sum of 2000
// increments per cycle). Above it the loop is elastic-perfectly-plastic: |M| never exceeds mu_r R* F_n and
// a steady cycle between -A and A dissipates 4 M_c (A - M_c / k_r), up to one step of plastic rotation
// missed at each reversal (2 x 2 pi A / 2000: 1e-2).
TEST(RollingEpsd2, TorqueAngleLoopIsElasticThenPlastic) {
  const Real muR = 0.1, normalForce = 0.05, kt = 2e5;
  const ContactParams cp = epsd2Pair(muR);
  const Real rEff = paperDefaultScene().species[kSteel].diameter / 4;
  ASSERT_NEAR(cp.effRadius, rEff, 1e-15);
  const Real kr = kt * rEff * rEff, mc = muR * rEff * normalForce;
  const TorqueLoop elastic = epsd2Loop(cp, normalForce, kt, 0.5 * mc / kr, 2, 2000);
  EXPECT_LT(elastic.maxLinearError, 1e-9);
  EXPECT_NEAR(elastic.maxTorque, 0.5 * mc, 1e-9 * mc);
  EXPECT_LT(std::abs(elastic.work), 1e-9 * 0.5 * kr * std::pow(0.5 * mc / kr, 2));
  const Real amplitude = 3 * mc / kr;
  const Real first = epsd2Loop(cp, normalForce, kt, amplitude, 1, 2000).work;
  const TorqueLoop three = epsd2Loop(cp, normalForce, kt, amplitude, 3, 2000);
  EXPECT_LE(three.maxTorque, mc * (1 + 1e-12));
  EXPECT_NEAR(three.maxTorque, mc, 1e-12 * mc);
  const Real area = 4 * mc * (amplitude - mc / kr);
  test::record("Epsd2_loop_area_ratio", (three.work - first) / 2 / area);
  EXPECT_NEAR((three.work - first) / 2, area, 1e-2 * area);
}

struct InclineRest {
  Real maxDisplacement = 0;  // largest distance from the start along the face [m]
  Real accel = 0;            // along the face, downhill, from the velocities at t1 and t2 [m/s^2]
};

// A steel bead at rest on the gentle face of tooth 3 of a kappa = 0 sawtooth (theta = atan(h/L)), Kondic
// at the wall and the given rolling law, followed for 0.12 s. The rolling spring starts at zero and, with
// no rolling dashpot, swings between 0 and twice the holding torque m g sin theta R; Kondic's force to
// keep the bead rolling is then up to 2/7 + 10/7 = 12/7 m g sin theta = 0.53 m g, so mu_s = mu_d = 0.8
// (0.76 m g at this angle) keeps the contact from sliding, as it must for a test of rolling alone.
InclineRest onIncline(Real toothHeight, RollingLaw law, Real muR) {
  Scene s = test::flatFloorScene();
  s.container.toothHeight = toothHeight;
  s.container.asymmetry = 0;
  s.container.orientation = ToothOrientation::SteepLeft;
  s.model.rolling = law;
  s.model.rollingFriction = muR;
  s.model.damping = DampingMode::Liggghts;
  s.solver.integrator = Integrator::Verlet;
  s.solver.dt = 1e-6;
  s.species[kSteel].wallStatic = s.species[kSteel].wallDynamic = 0.8;
  const Real L = s.container.period, h = toothHeight, len = std::hypot(L, h);
  const Vec2 apex(3 * L, h), t(L / len, -h / len), n(h / len, L / len);
  const Real R = s.species[kSteel].diameter / 2;
  const Real overlap = std::pow(test::massOf(s.species[kSteel]) * kG * (L / len) / test::hertzWall(s, kSteel).K, 2.0 / 3.0);
  const Vec2 c = apex + 0.008 * t + (R - overlap) * n;
  World w(s, InitialFill::Empty);
  w.addBead(kSteel, Vec3(c.x(), c.y(), s.container.gap / 2));
  const auto& p = w.particles();
  auto along = [&] { return p.vel[0][0] * t.x() + p.vel[1][0] * t.y(); };
  InclineRest r;
  Real v1 = 0, time1 = 0;
  const Real t1 = 0.02, t2 = test::slowBuild() ? 0.05 : 0.12;
  while (w.time() < t2 && !w.aborted()) {
    w.step();
    const Vec2 d(p.pos[0][0] - c.x(), p.pos[1][0] - c.y());
    r.maxDisplacement = std::max(r.maxDisplacement, std::abs(d.dot(t)));
    if (time1 == 0 && w.time() >= t1) time1 = w.time(), v1 = along();
  }
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  r.accel = (along() - v1) / (w.time() - time1);
  return r;
}

// theta = atan(14/43) = 18.0 deg, tan theta = 0.326. With mu_r = 0.5 the torque the bead needs to stay,
// m g sin theta R, is below the limit mu_r R m g cos theta: the rolling spring holds it, oscillating about
// its elastic deflection m g sin theta / k_t (~5e-8 m here, epsd2 has no damping) -- bounded at 1e-6 m,
// while a rolling bead covers 5/7 g sin theta t^2 / 2 = 1.6 cm in 0.12 s. With no rolling law it rolls at
// a = 5/7 g sin theta; with mu_r = 0.2 < tan theta, at the plastic limit, a = 5/7 g (sin theta - mu_r cos
// theta) (the constant torque mu_r R N: 1e-3, as the cdt stop above).
TEST(RollingEpsd2, HoldsABeadOnAnInclineBelowTheRollingFrictionAngle) {
  const Real h = 0.014, L = 0.043, sinT = h / std::hypot(L, h), cosT = L / std::hypot(L, h);
  const InclineRest held = onIncline(h, RollingLaw::Epsd2, 0.5);
  test::record("Epsd2_incline_max_displacement_m", held.maxDisplacement);
  EXPECT_LT(held.maxDisplacement, 1e-6);
  const InclineRest free = onIncline(h, RollingLaw::None, 0);
  const Real a = 5.0 / 7.0 * kG * sinT;
  EXPECT_NEAR(free.accel, a, 1e-3 * a);
  // At least half the analytic rolling distance a t^2 / 2 over the followed time (shorter under the
  // sanitizers), far above the held bead's 1e-6 m.
  const Real followed = test::slowBuild() ? 0.05 : 0.12;
  EXPECT_GT(free.maxDisplacement, 0.25 * a * followed * followed);
  const InclineRest plastic = onIncline(h, RollingLaw::Epsd2, 0.2);
  const Real ap = 5.0 / 7.0 * kG * (sinT - 0.2 * cosT);
  test::record("Epsd2_incline_plastic_a_over_expected", plastic.accel / ap);
  EXPECT_NEAR(plastic.accel, ap, 1e-3 * ap);
}

}  // namespace
}  // namespace saw
