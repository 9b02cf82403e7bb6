// Hertz-Mindlin tangential law (sim/tangential_laws.h) through its production unit and through World:
// the force-displacement loop at fixed overlap (Mindlin & Deresiewicz 1953 in the linear-spring form of
// LIGGGHTS, k_t = 8 G* sqrt(R* delta)), the energy of closed loops, the spring's rotation with the contact
// plane, a sphere on an incline (rolling a = 5/7 g sin theta; sliding a = g (sin theta - mu cos theta)) and
// the oblique impact on a flat wall (Thornton 1991; Di Renzo & Di Maio 2004; Kharaz, Gorham & Salman 2001).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/contact_params.h"
#include "sim/tangential_laws.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kSteel;

constexpr Real kG = 9.81;

// G* of two bodies, 1/G* = sum 2 (2 - nu)(1 + nu) / E (computed here, not by the solver).
Real shearModulus(Real E1, Real nu1, Real E2, Real nu2) {
  auto inv = [](Real E, Real nu) { return E > 0 ? 2 * (2 - nu) * (1 + nu) / E : 0; };
  return 1 / (inv(E1, nu1) + inv(E2, nu2));
}

// The steel-steel pair of the paper's materials with LIGGGHTS damping; e = 1 gives gamma_t = 0 (a pure spring).
ContactParams steelPair(Real restitution, Real mu) {
  Scene s = paperDefaultScene();
  s.model.damping = DampingMode::Liggghts;
  s.model.tangential = TangentialLaw::Mindlin;
  s.species[kSteel].restitution = restitution;
  s.friction.pairDynamic = {{mu, mu}, {mu, mu}};
  return buildContactTable(s).of(kSteel, kSteel);
}

struct LoopResult {
  Real maxLinearError = 0;  // max |F + k_t u| / (k_t A) while no slip has happened
  Real work = 0;            // -integral F du over the loop [J]: energy the contact took from the imposed motion
  Real maxForce = 0;
};

// Imposes u(t) = A sin(2 pi t / T) along x in the plane n = y, at a fixed overlap, for `cycles` cycles of
// `steps` steps each, and integrates the work on the contact.
LoopResult tangentialLoop(const ContactParams& cp, Real overlap, Real amplitude, int cycles, int steps) {
  const Real normalForce = cp.hertz * overlap * std::sqrt(overlap);
  const Real period = 1e-3, dt = period / steps;
  const Real kt = cp.tangentialStiffness * std::sqrt(overlap);
  LoopResult r;
  Real s[3] = {0, 0, 0};
  Real u = 0, previousForce = 0;
  bool slipped = false;
  for (int k = 0; k < cycles * steps; ++k) {
    const Real uNext = amplitude * std::sin(2 * kPi * (k + 1) / steps);
    const Real v = (uNext - u) / dt;
    const TangentialForce f =
        MindlinLaw::evaluate({0, 1, 0, v, 0, 0, v * v, overlap, normalForce}, cp, 0, dt, s);
    slipped = slipped || std::abs(f.fx) >= cp.muDynamic * normalForce * (1 - 1e-12);
    if (!slipped) r.maxLinearError = std::max(r.maxLinearError, std::abs(f.fx + kt * uNext) / (kt * amplitude));
    r.work -= 0.5 * (previousForce + f.fx) * (uNext - u);  // trapezoids: exact for a linear spring
    previousForce = f.fx;
    r.maxForce = std::max(r.maxForce, std::abs(f.fx));
    u = uNext;
  }
  return r;
}

// Below the Coulomb limit the spring is linear with k_t = 8 G* sqrt(R* delta): F = -k_t u to rounding
// (1e-9: the spring is a running sum of 2000 increments per cycle).
TEST(MindlinSpring, LinearBelowTheCoulombLimit) {
  const Scene s = paperDefaultScene();
  const ContactParams cp = steelPair(1.0, 0.4);
  const Species& steel = s.species[kSteel];
  const Real G = shearModulus(steel.youngs, steel.poisson, steel.youngs, steel.poisson);
  const Real rEff = steel.diameter / 4, overlap = 2e-6;
  EXPECT_NEAR(cp.tangentialStiffness * std::sqrt(overlap), 8 * G * std::sqrt(rEff * overlap), 1e-12 * cp.tangentialStiffness);
  EXPECT_EQ(cp.tangentialDampingCoef, 0) << "e = 1: no tangential damping";
  const Real normalForce = cp.hertz * std::pow(overlap, 1.5);
  const Real kt = 8 * G * std::sqrt(rEff * overlap);
  const Real amplitude = 0.5 * 0.4 * normalForce / kt;  // half the Coulomb limit
  const LoopResult r = tangentialLoop(cp, overlap, amplitude, 2, 2000);
  EXPECT_LT(r.maxLinearError, 1e-9);
  EXPECT_NEAR(r.maxForce, kt * amplitude, 1e-9 * kt * amplitude);
  // A closed elastic loop returns all its energy: |W| below 1e-9 of the peak spring energy.
  EXPECT_LT(std::abs(r.work), 1e-9 * 0.5 * kt * amplitude * amplitude);
}

// Above the limit the loop is elastic-perfectly-plastic: its area over a steady cycle between -A and A is
// 4 F_c (A - F_c / k_t), F_c = mu F_n. The discrete loop (2000 steps per cycle) misses at most one step of
// slip at each of the two reversals: 2 x 2 pi A / 2000 of the sliding length, so 1e-2 relative.
TEST(MindlinSpring, SlidingLoopDissipatesTheCoulombArea) {
  const ContactParams cp = steelPair(1.0, 0.4);
  const Real overlap = 2e-6, normalForce = cp.hertz * std::pow(overlap, 1.5);
  const Real kt = cp.tangentialStiffness * std::sqrt(overlap), fc = 0.4 * normalForce;
  const Real amplitude = 3 * fc / kt;
  // One cycle to reach the steady loop, then two measured.
  const Real first = tangentialLoop(cp, overlap, amplitude, 1, 2000).work;
  const Real three = tangentialLoop(cp, overlap, amplitude, 3, 2000).work;
  const Real area = 4 * fc * (amplitude - fc / kt);
  test::record("Mindlin_loop_area_ratio", (three - first) / 2 / area);
  EXPECT_NEAR((three - first) / 2, area, 1e-2 * area);
  EXPECT_LE(three - tangentialLoop(cp, overlap, amplitude, 2, 2000).work, area * (1 + 1e-2));
}

// The spring never creates energy: over closed loops of any amplitude, with or without damping, the work
// taken from the imposed motion is >= 0 (to rounding, 1e-12 of the peak spring energy).
TEST(MindlinSpring, ClosedLoopsNeverCreateEnergy) {
  for (const Real e : {1.0, 0.7, 0.3})
    for (const Real ratio : {0.1, 0.9, 1.5, 10.0}) {
      SCOPED_TRACE(::testing::Message() << "e=" << e << " A/A_c=" << ratio);
      const ContactParams cp = steelPair(e, 0.3);
      const Real overlap = 5e-6, normalForce = cp.hertz * std::pow(overlap, 1.5);
      const Real kt = cp.tangentialStiffness * std::sqrt(overlap), fc = 0.3 * normalForce;
      const Real amplitude = ratio * fc / kt;
      const LoopResult r = tangentialLoop(cp, overlap, amplitude, 3, 1000);
      EXPECT_GE(r.work, -1e-12 * 0.5 * kt * amplitude * amplitude);
    }
}

// A stuck contact whose plane turns (the normal rotates by 90 degrees about z over 1000 steps, no slip)
// keeps its spring in the plane and its length: |s . n| and the length change stay at rounding (1e-12).
TEST(MindlinSpring, RotatesWithTheContactPlane) {
  const ContactParams cp = steelPair(0.7, 0.4);
  const Real overlap = 2e-6, normalForce = cp.hertz * std::pow(overlap, 1.5);
  Real s[3] = {1e-7, 0, 0};  // along x, in the first plane (n = y)
  const Real length = 1e-7;
  for (int k = 1; k <= 1000; ++k) {
    const Real a = 0.5 * kPi * k / 1000;
    const Real nx = -std::sin(a), ny = std::cos(a);
    MindlinLaw::evaluate({nx, ny, 0, 0, 0, 0, 0, overlap, normalForce}, cp, 0, 1e-7, s);
    ASSERT_LT(std::abs(s[0] * nx + s[1] * ny), 1e-12 * length);
    ASSERT_NEAR(std::hypot(s[0], s[1], s[2]), length, 1e-12 * length);
  }
  // Turned with the plane: now along +y, where the tangent (cos a, sin a) that started as +x points.
  EXPECT_NEAR(s[1], length, 1e-9 * length);
}

// --- Through World ---------------------------------------------------------------------------------

Real staticOverlap(const Scene& s, int sp, Real cosTheta) {
  return std::pow(test::massOf(s.species[sp]) * kG * cosTheta / test::hertzWall(s, sp).K, 2.0 / 3.0);
}

struct InclineRun {
  Real accel = 0;      // along the face, downhill [m/s^2]
  Real spinAccel = 0;  // |d omega_z / dt| [rad/s^2]
};

// The gentle face of tooth 3 of a kappa = 0 sawtooth, from the apex (3L, h) down to (4L, 0) at
// theta = atan(h/L); the bead starts at rest 8 mm down the face. Acceleration and spin-up from the
// velocities at 20 ms and 120 ms (the spring's start-up oscillation is damped out by then).
InclineRun mindlinIncline(Real toothHeight, Real mu, Integrator integ) {
  Scene s = test::flatFloorScene();
  s.container.toothHeight = toothHeight;
  s.container.asymmetry = 0;
  s.container.orientation = ToothOrientation::SteepLeft;
  s.model.wallTangential = WallTangentialLaw::Mindlin;
  s.model.damping = DampingMode::Liggghts;
  s.solver.integrator = integ;
  s.solver.dt = 1e-6;
  s.species[kSteel].wallDynamic = mu;
  const Real L = s.container.period, h = toothHeight, len = std::hypot(L, h);
  const Vec2 apex(3 * L, h), t(L / len, -h / len), n(h / len, L / len);
  const Real R = s.species[kSteel].diameter / 2;
  const Vec2 c = apex + 0.008 * t + (R - staticOverlap(s, kSteel, L / len)) * n;
  World w(s, InitialFill::Empty);
  w.addBead(kSteel, Vec3(c.x(), c.y(), s.container.gap / 2));
  const auto& p = w.particles();
  auto along = [&] { return p.vel[0][0] * t.x() + p.vel[1][0] * t.y(); };
  const Real t1 = test::slowBuild() ? 0.01 : 0.02, t2 = test::slowBuild() ? 0.04 : 0.12;
  w.advanceTo(t1);
  const Real time1 = w.time(), v1 = along(), w1 = p.omega[2][0];
  w.advanceTo(t2);
  const Real time2 = w.time(), v2 = along(), w2 = p.omega[2][0];
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_LT(p.pos[0][0], 4 * L - 2 * R);
  return {(v2 - v1) / (time2 - time1), std::abs(w2 - w1) / (time2 - time1)};
}

// Rolling without slip (tan theta <= 3.5 mu): a = 5/7 g sin theta and omega-dot = a / R. The stuck spring
// keeps a residual tangential oscillation (period ~ 2 pi sqrt(m / k_t) ~ 10 us, damped by gamma_t), whose
// velocity amplitude enters the fitted a as at most ~1e-4 relative over the 0.1 s baseline: 1e-3.
TEST(MindlinIncline, RollsWithoutSlipAtFiveSevenths) {
  const Real L = 0.043;
  for (Integrator integ : test::heavyIntegrators())
    for (const Real h : {0.014, L * std::tan(30 * kPi / 180)}) {
      const Real sinT = h / std::hypot(L, h);
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " theta=" << std::asin(sinT) * 180 / kPi);
      const InclineRun r = mindlinIncline(h, 0.4, integ);
      const Real a = 5.0 / 7.0 * kG * sinT;
      test::record(std::string("Mindlin_roll_") + test::name(integ) + "_a_over_expected", r.accel / a);
      EXPECT_NEAR(r.accel, a, 1e-3 * a);
      EXPECT_NEAR(r.spinAccel, a / 3e-3, 1e-3 * a / 3e-3);
    }
}

// Sliding above the friction angle (tan 30 deg = 0.577 > 3.5 mu = 0.28): a = g (sin - mu cos) and
// omega-dot = 5 mu g cos / (2R). The spring sits at the Coulomb limit the whole time, so the friction force
// is mu F_n every step and both rates are exact up to the normal force's oscillation about m g cos theta
// (its Hertz oscillation is damped within ~1 ms): 1e-4.
TEST(MindlinIncline, SlidesAboveTheFrictionAngle) {
  const Real L = 0.043, theta = 30 * kPi / 180, mu = 0.08;
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    const InclineRun r = mindlinIncline(L * std::tan(theta), mu, integ);
    const Real a = kG * (std::sin(theta) - mu * std::cos(theta));
    const Real wdot = 5 * mu * kG * std::cos(theta) / (2 * 3e-3);
    test::record(std::string("Mindlin_slide_") + test::name(integ) + "_a_over_expected", r.accel / a);
    EXPECT_NEAR(r.accel, a, 1e-4 * a);
    EXPECT_NEAR(r.spinAccel, wdot, 1e-4 * wdot);
  }
}

struct Rebound {
  Real dvNormal = 0, dvTangential = 0, dSpinR = 0;  // changes of v_y, v_x and R omega_z [m/s]
  Real slipAfter = 0;                              // contact-point velocity v_x + R omega_z after [m/s]
};

// A steel bead hits the flat PMMA floor (Mindlin at the wall, no gravity) at vn = 0.5 m/s with tangential
// speed vt and no spin; it is followed until it has left the floor.
Rebound obliqueImpact(Real vt, Real mu, Integrator integ) {
  Scene s = test::flatFloorScene();
  s.model.wallTangential = WallTangentialLaw::Mindlin;
  s.model.damping = DampingMode::Liggghts;
  s.model.gravity = 0;
  s.solver.integrator = integ;
  s.solver.dt = 1e-7;
  s.species[kSteel].wallDynamic = mu;
  World w(s, InitialFill::Empty);
  const Real R = s.species[kSteel].diameter / 2, vn = 0.5;
  w.addBead(kSteel, Vec3(0.05, R + 2e-6, s.container.gap / 2), Vec3(vt, -vn, 0));
  const auto& p = w.particles();
  while (!(p.pos[1][0] > R + 2e-6 && p.vel[1][0] > 0) && w.time() < 1e-3) w.step();
  EXPECT_LT(w.time(), 1e-3) << "the bead must leave the floor";
  return {p.vel[1][0] + vn, p.vel[0][0] - vt, R * p.omega[2][0], p.vel[0][0] + R * p.omega[2][0]};
}

// Gross sliding (tan of the incidence angle above 7/2 mu (1 + e)): the friction impulse is mu times the
// normal one, so dv_t = -mu dv_n and R d omega = -5/2 mu dv_n exactly; the kernel applies mu F_n at every
// step of the contact and both integrators are linear in the force: 1e-6 relative (rounding of the sums).
TEST(MindlinObliqueImpact, SlidingRegimeFollowsTheImpulseRatio) {
  const Real mu = 0.3;
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    const Rebound r = obliqueImpact(2 * 3.5 * mu * 2 * 0.5, mu, integ);  // twice the threshold at e <= 1
    EXPECT_GT(r.dvNormal, 0.5);
    EXPECT_NEAR(r.dvTangential, -mu * r.dvNormal, 1e-6 * mu * r.dvNormal);
    EXPECT_NEAR(r.dSpinR, -2.5 * mu * r.dvNormal, 1e-6 * 2.5 * mu * r.dvNormal);
    EXPECT_GT(r.slipAfter, 0) << "still sliding at separation";
  }
}

// Thornton's trend (Thornton 1991; Di Renzo & Di Maio 2004, their Fig. 5; measured by Kharaz, Gorham &
// Salman 2001): with the normalised incidence psi = 2 vt / (7 mu (1 + e) vn), the friction impulse ratio
// dv_t / (mu dv_n) grows with psi and is 1 from psi = 1 on (1e-6, as in the test above). Below, in the
// partial-slip range, the tangential spring reverses the contact-point velocity at rebound (negative
// tangential restitution, Maw, Barber & Fawcett 1976; -0.24 v_t here at psi = 0.6), while a sliding impact
// leaves it forward.
TEST(MindlinObliqueImpact, ReboundFollowsThorntonsTrend) {
  const Real mu = 0.3;
  const Integrator integ = Integrator::Gear5;
  std::vector<Real> ratios;
  Real slipPartial = 0, slipSliding = 0;
  for (const Real psi : {0.1, 0.3, 0.6, 1.5}) {
    const Real vt = psi * 3.5 * mu * 1.8 * 0.5;  // (1 + e) ~ 1.8 for e ~ 0.8 at 0.5 m/s
    const Rebound r = obliqueImpact(vt, mu, integ);
    ratios.push_back(-r.dvTangential / (mu * r.dvNormal));
    test::record("Mindlin_impact_ratio_psi" + std::to_string(psi), ratios.back());
    test::record("Mindlin_impact_slip_over_vt_psi" + std::to_string(psi), r.slipAfter / vt);
    if (psi == 0.6) slipPartial = r.slipAfter / vt;
    if (psi == 1.5) slipSliding = r.slipAfter / vt;
  }
  for (std::size_t k = 1; k < ratios.size(); ++k) EXPECT_GT(ratios[k], ratios[k - 1]);
  EXPECT_LT(ratios.front(), 1);
  EXPECT_NEAR(ratios.back(), 1, 1e-6);
  EXPECT_LT(slipPartial, -0.1) << "partial slip: the contact point rebounds backwards";
  EXPECT_GT(slipSliding, 0.1) << "gross sliding: the contact point still moves forwards";
}

// A wall spring lives as long as its contact: once the bead has left the floor no spring of it is kept
// (a stale one would resume at the next touch of the same wall feature). The impacting bead is the second
// of two, so its springs are not the first entries of the per-bead arrays.
TEST(MindlinWallSpring, EndsWithItsContact) {
  Scene s = test::flatFloorScene();
  s.model.wallTangential = WallTangentialLaw::Mindlin;
  s.model.damping = DampingMode::Liggghts;
  s.model.gravity = 0;
  s.solver.dt = 1e-7;
  World w(s, InitialFill::Empty);
  const Real R = s.species[kSteel].diameter / 2;
  w.addBead(kSteel, Vec3(0.02, 10 * R, s.container.gap / 2), Vec3(0, 0, 0));  // at rest in mid-air
  w.addBead(kSteel, Vec3(0.05, R + 2e-6, s.container.gap / 2), Vec3(0.3, -0.5, 0));
  const auto& p = w.particles();
  bool touched = false;
  while (!(p.pos[1][1] > R + 2e-6 && p.vel[1][1] > 0) && w.time() < 1e-3) {
    w.step();
    touched = touched || !w.state().contacts.walls.empty();
  }
  ASSERT_LT(w.time(), 1e-3) << "the bead must leave the floor";
  EXPECT_TRUE(touched) << "the impact must have had a wall spring";
  w.step();
  EXPECT_TRUE(w.state().contacts.walls.empty()) << w.state().contacts.walls.size() << " springs outlive their contact";
}

}  // namespace
}  // namespace saw
