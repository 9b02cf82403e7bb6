// Kondic (1999) wall friction through World::step: docs/MODEL.md §3 T4 (sliding becomes rolling), T5
// (incline, on a real sawtooth face) and T10 (rolling on a horizontally shaken floor, the 2/7 law).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/drive.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kSteel;

constexpr Real kG = 9.81;

// Static overlap on a surface whose normal makes angle theta with the vertical: (m g cos / K)^(2/3).
Real staticOverlap(const Scene& s, int sp, Real cosTheta) {
  return std::pow(test::massOf(s.species[sp]) * kG * cosTheta / test::hertzWall(s, sp).K, 2.0 / 3.0);
}

// Contact-point slip on the floor (normal +y): v - R omega x n, x component = v_x + R omega_z.
Real floorSlip(const World& w) {
  const auto& p = w.particles();
  return p.vel[0][0] + p.radius[0] * p.omega[2][0];
}

// T4: v0 along x, omega0 = 0, resting at its static overlap. Sliding decelerates at mu_d g and spins up
// at 5 mu_d g/(2R) until v = R omega at t* = 2 v0/(7 mu_d g), s* = 12 v0^2/(49 mu_d g); then v = 5/7 v0
// and KE/KE0 = 5/7. Tolerances (docs/MODEL.md §3 T4): t* within dt (we allow the step on either side of the
// analytic instant, 2 dt, because the switch is detected at the step after the slip crosses zero),
// v_f within 1e-5 relative; "stays rolling" = slip below 1e-9 m/s for the rest of the run.
// Gear removes the last residual slip over tau = 20 dt instead of in one step (a deadbeat feedback is
// unstable under Gear's corrector, see World): the rolling branch takes over at a slip of at most
// 3.5 mu_s g tau and the slip then decays as exp(-t/tau) to 1e-9 m/s, so t* is later by up to
// tau ln(3.5 mu_s g tau / 1e-9) = 250 dt, and s* by v times that.
TEST(T4SlidingToRolling, KondicFiveSevenths) {
  struct Case {
    Real v0, muD, tStar, sStar;
  };
  const Case cases[] = {{1.0, 0.3, 0.097083, 0.083214}, {0.5, 0.4, 0.036406, 0.015603}};
  for (Integrator integ : test::heavyIntegrators())
    for (const Case& c : cases) {
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " v0=" << c.v0 << " mu_d=" << c.muD);
      EXPECT_NEAR(2 * c.v0 / (7 * c.muD * kG), c.tStar, 1e-6);
      EXPECT_NEAR(12 * c.v0 * c.v0 / (49 * c.muD * kG), c.sStar, 1e-6);
      Scene s = test::flatFloorScene();
      s.solver.integrator = integ;
      s.solver.dt = 1e-6;  // the prototype's step (docs/MODEL.md §1.7)
      s.species[kSteel].wallDynamic = c.muD;
      s.species[kSteel].wallStatic = c.muD + 0.1;
      World w(s, InitialFill::Empty);
      const Real R = s.species[kSteel].diameter / 2, x0 = 0.05;
      w.addBead(kSteel, Vec3(x0, R - staticOverlap(s, kSteel, 1), s.container.gap / 2), Vec3(c.v0, 0, 0));
      const auto& p = w.particles();
      const Real m = p.mass[0], I = 1 / p.invInertia[0];
      const Real ke0 = 0.5 * m * c.v0 * c.v0;
      while (std::abs(floorSlip(w)) > 1e-9 && w.time() < 2 * c.tStar) w.step();
      const Real tau = integ == Integrator::Gear5 ? 20 * s.solver.dt : 0;
      const Real lag = tau > 0 ? tau * std::log(3.5 * s.species[kSteel].wallStatic * kG * tau / 1e-9) : 0;
      const std::string key = std::string("T4_") + test::name(integ) + "_v" + std::to_string(c.v0);
      test::record(key + "_tStar", w.time());
      test::record(key + "_sStar", p.pos[0][0] - x0);
      EXPECT_NEAR(w.time(), c.tStar + 0.5 * lag, 2 * s.solver.dt + 0.5 * lag);
      EXPECT_NEAR(p.pos[0][0] - x0, c.sStar, 1e-5 * c.sStar + c.v0 * lag);
      const Real tEnd = c.tStar + (test::slowBuild() ? 0.005 : 0.03);
      Real maxSlip = 0;
      while (w.time() < tEnd) {
        w.step();
        maxSlip = std::max(maxSlip, std::abs(floorSlip(w)));
      }
      EXPECT_LT(maxSlip, 1e-9);
      const Real v = p.vel[0][0], wz = p.omega[2][0];
      test::record(key + "_vFinal", v);
      test::record(key + "_maxSlipAfter", maxSlip);
      EXPECT_NEAR(v, 5.0 / 7.0 * c.v0, 1e-5 * v);
      EXPECT_NEAR(-R * wz, v, 1e-9);
      const Real ke = 0.5 * m * v * v + 0.5 * I * wz * wz;
      EXPECT_NEAR(ke / ke0, 5.0 / 7.0, 1e-5);
    }
}

struct InclineRun {
  Real accel = 0;       // along the face, downhill [m/s^2]
  Real spinAccel = 0;   // |d omega_z / dt| [rad/s^2]
};

// T5 on a kappa = 0 sawtooth: the gentle face of tooth 3 runs from the apex (3L, h) down to (4L, 0) at
// theta = atan(h/L). The bead starts at rest 8 mm down the face at its static overlap; acceleration
// and spin-up are fitted from the velocities at 20 ms and 120 ms (>= 0.1 s, docs/MODEL.md §3 T5).
InclineRun incline(Real toothHeight, Real muS, Real muD, Integrator integ) {
  Scene s = test::flatFloorScene();
  s.container.toothHeight = toothHeight;
  s.container.asymmetry = 0;
  s.container.orientation = ToothOrientation::SteepLeft;
  s.solver.integrator = integ;
  s.solver.dt = 1e-6;
  s.species[kSteel].wallStatic = muS;
  s.species[kSteel].wallDynamic = muD;
  const Real L = s.container.period, h = toothHeight, len = std::hypot(L, h);
  const Vec2 apex(3 * L, h), t(L / len, -h / len), n(h / len, L / len);
  const Real R = s.species[kSteel].diameter / 2;
  const Vec2 c = apex + 0.008 * t + (R - staticOverlap(s, kSteel, L / len)) * n;
  World w(s, InitialFill::Empty);
  w.addBead(kSteel, Vec3(c.x(), c.y(), s.container.gap / 2));
  const auto& p = w.particles();
  auto along = [&] { return p.vel[0][0] * t.x() + p.vel[1][0] * t.y(); };
  w.advanceTo(0.02);
  const Real t1 = w.time(), v1 = along(), w1 = p.omega[2][0];
  w.advanceTo(0.12);
  const Real t2 = w.time(), v2 = along(), w2 = p.omega[2][0];
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  // Still on the face interior, away from the valley's vertical face.
  EXPECT_LT(p.pos[0][0], 4 * L - 2 * R);
  return {(v2 - v1) / (t2 - t1), std::abs(w2 - w1) / (t2 - t1)};
}

// T5 rolling (tan theta <= 3.5 mu_s): a = 5/7 g sin theta, omega-dot = a/R; 1e-6 relative
// (docs/MODEL.md §3 T5). 18.034 deg is the paper's kappa = 0 tooth face (h = 1.4 cm, L = 4.3 cm).
TEST(T5Incline, RollingOnToothFace) {
  const Real L = 0.043;
  struct Case {
    Real h, a;
  };
  const Case cases[] = {{0.014, 2.16931}, {L * std::tan(10 * kPi / 180), 1.21678}, {L * std::tan(30 * kPi / 180), 3.50357}};
  for (Integrator integ : test::heavyIntegrators())
    for (const Case& c : cases) {
      if (test::slowBuild() && c.h != 0.014) continue;  // slow builds: the paper's tooth face only
      const Real sinT = c.h / std::hypot(L, c.h);
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " theta=" << std::asin(sinT) * 180 / kPi);
      EXPECT_NEAR(5.0 / 7.0 * kG * sinT, c.a, 1e-5);
      const InclineRun r = incline(c.h, 0.4, 0.3, integ);
      const Real a = 5.0 / 7.0 * kG * sinT;
      test::record(std::string("T5_roll_") + test::name(integ) + "_h" + std::to_string(c.h) + "_a", r.accel);
      EXPECT_NEAR(r.accel, a, 1e-6 * a);
      EXPECT_NEAR(r.spinAccel, a / 3e-3, 1e-6 * a / 3e-3);
    }
}

// T5 sliding (tan 30 deg = 0.577 > 3.5 mu_s = 0.35): a = g (sin - mu_d cos) = 4.225 m/s^2 and
// omega-dot = 5 mu_d g cos/(2R), 1e-6 relative (docs/MODEL.md §3 T5).
TEST(T5Incline, SlidingOnSteepFace) {
  const Real L = 0.043, theta = 30 * kPi / 180, muD = 0.08;
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    const InclineRun r = incline(L * std::tan(theta), 0.1, muD, integ);
    const Real a = kG * (std::sin(theta) - muD * std::cos(theta));
    test::record(std::string("T5_slide_") + test::name(integ) + "_a", r.accel);
    test::record(std::string("T5_slide_") + test::name(integ) + "_wdot", r.spinAccel);
    EXPECT_NEAR(a, 4.225, 1e-3);
    EXPECT_NEAR(r.accel, a, 1e-6 * a);
    const Real wdot = 5 * muD * kG * std::cos(theta) / (2 * 3e-3);
    EXPECT_NEAR(r.spinAccel, wdot, 1e-6 * wdot);
  }
}

struct ShakenRun {
  Real maxError = 0;  // max |x_c - x_c0 + 5/7 (X - X0)| [m]
  Real maxSlip = 0;   // max |v_x + R omega_z| [m/s]
};

// T10: a steel bead resting on a floor shaken horizontally at 5.7 Hz, x0 = 1 cm (a0 = 12.8265 m/s^2).
// Rolling: lab x = 2/7 (X - X0), i.e. container-frame x_c - x_c0 = -5/7 (X - X0). Checked every step
// over one drive period (both signs of A; 0.3 periods in slow builds).
ShakenRun shakenFloor(Real muS, Integrator integ) {
  Scene s = test::flatFloorScene();
  s.solver.integrator = integ;
  s.solver.dt = 1e-6;
  s.drive.direction = DriveDirection::Horizontal;
  s.drive.frequency = 5.7;
  s.drive.amplitude = 0.01;
  s.species[kSteel].wallStatic = muS;
  s.species[kSteel].wallDynamic = 0.3;
  World w(s, InitialFill::Empty);
  const Real R = s.species[kSteel].diameter / 2, x0 = 0.2;
  w.addBead(kSteel, Vec3(x0, R - staticOverlap(s, kSteel, 1), s.container.gap / 2));
  const Real X0 = driveAt(s.drive, 0).displacement.x();
  ShakenRun r;
  const Real tEnd = (test::slowBuild() ? 0.3 : 1.0) / s.drive.frequency;
  while (w.time() < tEnd && !w.aborted()) {
    w.step();
    const Real X = driveAt(s.drive, w.time()).displacement.x();
    r.maxError = std::max(r.maxError, std::abs(w.particles().pos[0][0] - x0 + 5.0 / 7.0 * (X - X0)));
    r.maxSlip = std::max(r.maxSlip, std::abs(floorSlip(w)));
  }
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  return r;
}

// Rolling at mu_s = 0.4: a0 = 12.8265 < 3.5 mu_s g = 13.734; error <= 1e-9 m (docs/MODEL.md §3 T10).
TEST(T10ShakenFloor, RollsWithTwoSevenths) {
  Drive d;
  d.frequency = 5.7;
  d.amplitude = 0.01;
  EXPECT_NEAR(d.amplitude * std::pow(2 * kPi * d.frequency, 2), 12.8265, 1e-4);
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    const ShakenRun r = shakenFloor(0.4, integ);
    test::record(std::string("T10_roll_") + test::name(integ) + "_maxErr", r.maxError);
    test::record(std::string("T10_roll_") + test::name(integ) + "_maxSlip", r.maxSlip);
    EXPECT_LT(r.maxError, 1e-9);
    EXPECT_LT(r.maxSlip, 1e-9);
  }
}

// Slipping at mu_s = 0.37 (a0 / (3.5 mu_s g) = 1.01): the bead must leave the 2/7 law
// (docs/MODEL.md §3 T10). A clear slip: >= 1e-4 m/s and >= 1 um off the rolling trajectory.
TEST(T10ShakenFloor, SlipsAboveTheLimit) {
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    const ShakenRun r = shakenFloor(0.37, integ);
    test::record(std::string("T10_slip_") + test::name(integ) + "_maxErr", r.maxError);
    test::record(std::string("T10_slip_") + test::name(integ) + "_maxSlip", r.maxSlip);
    EXPECT_GT(r.maxSlip, 1e-4);
    EXPECT_GT(r.maxError, 1e-6);
  }
}


// Simultaneous contacts (a gap of 1.1 d makes a bead touching the base and both plates frequent): a steel
// bead pinched between the plates with overlap delta_p at each (normal force N_p = K delta_p^1.5, the
// plate contact's Hertz K), rolling along x on the floor (omega_z = -v/R). The plates' contact points slip
// at v, since the spin is about their normal, so both slide, mu_d N_p each against v; their torques
// cancel, so together they act as F_p = 2 mu_d N_p through the centre, and rolling on the floor gives
// m a = -F_p + f, I alpha = R f with a = -R alpha: a = -5/7 F_p / m. Kondic's law treats the three contacts
// one after another (docs/MODEL.md §1.7, item 5). Reversed (plates first), the floor's rolling force sees
// the plates' friction in the same step and the floor never slips (< 1e-9 m/s). In the order found (floor
// first), it sees it one step late, through its deadbeat slip removal: the floor slips by the one step's
// (F_p/m) dt and the centre lags by 2/7 of it, without accumulating. Both orders follow the analytic
// velocity within (F_p/m) dt over 40 ms (as found: 0.29 of it, the 2/7; reversed: 1e-8 of it), and agree
// with each other within the same bound.
TEST(WallContactOrder, APinchedBeadRollsAlikeInEitherOrder) {
  const Real deltaP = 1e-7, v0 = 0.3, muP = 0.3, tEnd = 0.04;
  Real vEnd[2] = {0, 0}, bound = 0;
  for (WallContactOrder order : {WallContactOrder::AsFound, WallContactOrder::Reversed}) {
    const bool reversed = order == WallContactOrder::Reversed;
    SCOPED_TRACE(reversed ? "reversed" : "as_found");
    Scene s = test::flatFloorScene(Dimension::Slab);
    s.model.wallContactOrder = order;
    s.solver.integrator = Integrator::Verlet;
    s.solver.dt = 1e-6;
    Species& st = s.species[kSteel];
    st.plateDynamic = muP;
    st.plateStatic = muP + 0.1;
    st.wallDynamic = 0.5;  // the floor's rolling force, 2/7 F_p, is far below mu_s m g
    st.wallStatic = 0.6;
    const Real R = st.diameter / 2;
    s.container.gap = st.diameter - 2 * deltaP;
    World w(s, InitialFill::Empty);
    w.addBead(kSteel, Vec3(0.05, R - staticOverlap(s, kSteel, 1), s.container.gap / 2), Vec3(v0, 0, 0),
              Vec3(0, 0, -v0 / R));
    const auto& p = w.particles();
    const Real m = p.mass[0];
    const Real fP = 2 * muP * test::hertzWall(s, kSteel).K * std::pow(deltaP, 1.5);
    const Real a = 5.0 / 7.0 * fP / m;
    bound = fP / m * s.solver.dt;
    ASSERT_GT(a * tEnd, 10000 * bound);  // the plates' friction is a clear signal against the bound
    Real maxSlip = 0, maxError = 0;
    while (w.time() < tEnd - 0.5 * s.solver.dt) {
      w.step();
      maxSlip = std::max(maxSlip, std::abs(floorSlip(w)));
      maxError = std::max(maxError, std::abs(p.vel[0][0] - (v0 - a * w.time())));
    }
    ASSERT_FALSE(w.aborted()) << w.abortReason();
    test::record(std::string("WallContactOrder_") + (reversed ? "reversed" : "as_found") + "_maxError_over_bound",
                 maxError / bound);
    EXPECT_LT(maxError, bound);
    EXPECT_LT(maxSlip, reversed ? 1e-9 : 1.5 * bound);  // as found: one step's (F_p/m) dt, with room for rounding
    EXPECT_NEAR(p.vel[2][0], 0, 1e-9);  // the plates press symmetrically
    vEnd[reversed ? 1 : 0] = p.vel[0][0];
  }
  EXPECT_NEAR(vEnd[0], vEnd[1], bound);
}

}  // namespace
}  // namespace saw
