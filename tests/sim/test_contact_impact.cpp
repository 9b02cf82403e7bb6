// Binary collisions through World::step (contact detection, eq. 1 force law, both integrators):
// docs/MODEL.md §3 T1 (normal impact on a PMMA wall), T2 (drop test) and T3 (head-on bead collisions).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/restitution_calibration.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kPlastic;
using test::kSteel;

constexpr Integrator kBoth[] = {Integrator::Gear5, Integrator::Verlet};

struct Impact {
  Real restitution = 0;   // -v_after / v_before
  Real contactTime = 0;   // from the interpolated zero crossings of the overlap [s]
  Real maxOverlap = 0;    // largest sampled overlap [m]
};

// A bead at speed v0 normal to the flat floor (gravity off), dt = t_c/50 (docs/MODEL.md §3 T1).
// The rebound speed is read 50 steps after separation: Gear's r3..r5 still carry contact-phase
// values for a few steps (docs/MODEL.md §2.1 pitfall). The contact duration interpolates the onset and
// the end of the overlap linearly between steps (error O(dt^2)), not the step count (quantised to dt,
// 2 % of t_c at N = 50).
Impact floorImpact(Scene s, int sp, Real v0, Integrator integ) {
  s.model.gravity = 0;
  s.solver.integrator = integ;
  const test::Hertz hz = test::hertzWall(s, sp);
  const Real dt = hz.contactTime(v0) / 50;
  s.solver.dt = dt;
  World w(s, InitialFill::Empty);
  const Real R = s.species[sp].diameter / 2;
  // Start 3.3 steps of flight above the floor, so the onset phase is not a grid point.
  w.addBead(sp, Vec3(0.2, R + 3.3 * v0 * dt, s.container.gap / 2), Vec3(0, -v0, 0));
  Impact r;
  int after = 0;
  bool started = false;
  Real prev = R - w.particles().pos[1][0], tStart = 0, tEnd = 0;
  for (int k = 0; k < 100000 && after < 50; ++k) {
    w.step();
    const Real overlap = R - w.particles().pos[1][0];
    if (overlap > 0) {
      if (!started) tStart = w.time() - dt * overlap / (overlap - prev);
      started = true;
      r.maxOverlap = std::max(r.maxOverlap, overlap);
    } else if (started) {
      if (after == 0) tEnd = w.time() - dt * overlap / (overlap - prev);
      ++after;
    }
    prev = overlap;
  }
  EXPECT_EQ(after, 50) << "the bead did not separate. " << w.abortReason();
  r.contactTime = tEnd - tStart;
  r.restitution = w.particles().vel[1][0] / v0;
  return r;
}

// T1 (a): gamma = 0 (e = 1: calibrateBeta returns 0). Tolerances from docs/MODEL.md §3 T1 (a): e = 1 +-
// 1e-4 (elastic error at N = 50 is <= 4e-5, §2.3), duration within 2 dt + 1e-3 t_c, delta_max within
// 2e-3 relative (peak sampling error (pi/N)^2/8 = 5e-4).
TEST(T1NormalImpact, ElasticMatchesHertz) {
  struct Case {
    int sp;
    Real v0, tc, dmax;  // docs/MODEL.md §3 T1 table
  };
  const Case cases[] = {{kSteel, 0.5, 9.474e-5, 1.6094e-5},
                        {kSteel, 1.0, 8.2476e-5, 2.8022e-5},
                        {kPlastic, 0.5, 5.7379e-5, 9.7475e-6},
                        {kPlastic, 1.0, 4.9951e-5, 1.6971e-5}};
  for (Integrator integ : kBoth)
    for (const Case& c : cases) {
      Scene s = test::flatFloorScene();
      for (Species& sp : s.species) sp.restitution = 1;
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " " << s.species[c.sp].name << " v0=" << c.v0);
      const test::Hertz hz = test::hertzWall(s, c.sp);
      // The closed forms reproduce the table to 5e-4: the table uses Table 1's masses (0.872 g, 0.093 g),
      // the solver rho pi d^3/6 (0.8724 g, 0.09297 g; docs/MODEL.md §1.2), and t_c ~ m^(2/5).
      EXPECT_NEAR(hz.contactTime(c.v0), c.tc, 5e-4 * c.tc);
      EXPECT_NEAR(hz.maxOverlap(c.v0), c.dmax, 5e-4 * c.dmax);
      const Impact r = floorImpact(s, c.sp, c.v0, integ);
      const Real dt = hz.contactTime(c.v0) / 50;
      const std::string key = std::string("T1a_") + test::name(integ) + "_" + s.species[c.sp].name + "_v" + std::to_string(c.v0);
      test::record(key + "_e", r.restitution);
      test::record(key + "_tc", r.contactTime);
      test::record(key + "_dmax", r.maxOverlap);
      EXPECT_NEAR(r.restitution, 1.0, 1e-4);
      EXPECT_NEAR(r.contactTime, c.tc, 2 * dt + 1e-3 * c.tc);
      EXPECT_NEAR(r.maxOverlap, c.dmax, 2e-3 * c.dmax);
    }
}

// T1 (b): tsuji and paper_calibrated at v_ref = v0 give the target e (the calibration includes the
// clamp F_n >= 0, which is on by default). Tolerance 3e-3 (docs/MODEL.md §3 T1 (b); the damped error at
// N = 50 is <= 2.1e-3, §2.3). t_c and delta_max relative to elastic Hertz, +-1 % (§3 T1 (b)): §1.4
// quotes 1.043/0.875 (e = 0.7) and 1.015/0.947 (e = 0.87) for the unclamped laws. With the clamp the
// calibrated damping is stronger and the ratios move (Tsuji steel: delta_max 0.867), so the runs are
// compared with the clamped unit collision (restitution_calibration, itself checked against
// docs/MODEL.md §3 T12), and that one with the ratios of docs/MODEL.md §1.4 within 1 %.
TEST(T1NormalImpact, DampedHitsTargetRestitution) {
  for (DampingMode mode : {DampingMode::Tsuji, DampingMode::PaperCalibrated})
    for (Integrator integ : kBoth)
      for (int sp : {kSteel, kPlastic}) {
        Scene s = test::flatFloorScene();
        s.model.damping = mode;
        const Real v0 = 0.5;
        s.model.calibrationSpeed = v0;
        SCOPED_TRACE(::testing::Message() << (mode == DampingMode::Tsuji ? "tsuji " : "paper_calibrated ")
                                          << test::name(integ) << " " << s.species[sp].name);
        const Impact r = floorImpact(s, sp, v0, integ);
        const test::Hertz hz = test::hertzWall(s, sp);
        const bool steel = sp == kSteel;
        const Real e = steel ? 0.700 : 0.870;
        const std::string key = std::string("T1b_") + (mode == DampingMode::Tsuji ? "tsuji_" : "calibrated_") +
                                test::name(integ) + "_" + s.species[sp].name;
        test::record(key + "_e", r.restitution);
        test::record(key + "_tcRatio", r.contactTime / hz.contactTime(v0));
        test::record(key + "_dmaxRatio", r.maxOverlap / hz.maxOverlap(v0));
        EXPECT_NEAR(r.restitution, e, 3e-3);
        const CollisionLaw law = mode == DampingMode::Tsuji ? CollisionLaw::Tsuji : CollisionLaw::SqrtDelta;
        const CollisionOutcome unit = simulateUnitCollision(law, calibrateBeta(law, e, true), true);
        const Real tcRatio = unit.contactTime / kHertzUnitContactTime;
        const Real dmaxRatio = unit.maxOverlap / std::pow(1.25, 0.4);
        EXPECT_NEAR(tcRatio, steel ? 1.043 : 1.015, 0.01);
        EXPECT_NEAR(dmaxRatio, steel ? 0.875 : 0.947, 0.01);
        EXPECT_NEAR(r.contactTime / hz.contactTime(v0), tcRatio, 0.01 * tcRatio);
        EXPECT_NEAR(r.maxOverlap / hz.maxOverlap(v0), dmaxRatio, 0.01 * dmaxRatio);
      }
}

// T1 (c): paper_literal gives the e_eff of the docs/MODEL.md §3 T1 table; the table is unclamped, and the
// clamp changes it by < 1e-3 (§1.4), inside the 3e-3 tolerance of §3 T1 (c).
TEST(T1NormalImpact, PaperLiteralRestitution) {
  struct Case {
    int sp;
    Real v0, e;
  };
  const Case cases[] = {{kSteel, 0.5, 0.9440}, {kSteel, 1.0, 0.9360}, {kPlastic, 0.5, 0.9802}, {kPlastic, 1.0, 0.9773}};
  for (Integrator integ : kBoth)
    for (const Case& c : cases) {
      Scene s = test::flatFloorScene();
      s.model.damping = DampingMode::PaperLiteral;
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " " << s.species[c.sp].name << " v0=" << c.v0);
      const Real e = floorImpact(s, c.sp, c.v0, integ).restitution;
      test::record(std::string("T1c_") + test::name(integ) + "_" + s.species[c.sp].name + "_v" + std::to_string(c.v0), e);
      EXPECT_NEAR(e, c.e, 3e-3);
    }
}

// T1 (d): paper_calibrated (v_ref = 0.5 m/s) is velocity dependent, beta ~ v^(1/5):
// e(0.1) = 0.771 and e(2.0) = 0.626 for steel, +-3e-3 (docs/MODEL.md §3 T1 (d)). docs/MODEL.md computed these
// for the unclamped law (restitution_paper.out), so this case runs with clampAttractive = false.
TEST(T1NormalImpact, PaperCalibratedVelocityScaling) {
  for (Integrator integ : kBoth)
    for (auto [v0, e] : {std::pair{0.1, 0.771}, std::pair{2.0, 0.626}}) {
      Scene s = test::flatFloorScene();
      s.model.damping = DampingMode::PaperCalibrated;
      s.model.calibrationSpeed = 0.5;
      s.model.clampAttractive = false;
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " v0=" << v0);
      const Real eMeasured = floorImpact(s, kSteel, v0, integ).restitution;
      test::record(std::string("T1d_") + test::name(integ) + "_v" + std::to_string(v0), eMeasured);
      EXPECT_NEAR(eMeasured, e, 3e-3);
    }
}

// T1 (d) with the clamp on (the default): calibrated with the clamp at 0.5 m/s, e(v) differs from the
// unclamped table by up to 5e-3 at 2 m/s (0.632 instead of 0.626). The expected value is the clamped unit
// collision at beta* (v/v_ref)^(1/5) (docs/MODEL.md §1.4 scaling), tolerance 3e-3 as T1 (d).
TEST(T1NormalImpact, PaperCalibratedVelocityScalingClamped) {
  const Real bStar = calibrateBeta(CollisionLaw::SqrtDelta, 0.7, true);
  for (Integrator integ : kBoth)
    for (Real v0 : {0.1, 2.0}) {
      Scene s = test::flatFloorScene();
      s.model.damping = DampingMode::PaperCalibrated;
      s.model.calibrationSpeed = 0.5;
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " v0=" << v0);
      const Real e = simulateUnitCollision(CollisionLaw::SqrtDelta, bStar * std::pow(v0 / 0.5, 0.2), true).restitution;
      EXPECT_NEAR(e, v0 < 1 ? 0.771 : 0.626, 6e-3);
      const Real eMeasured = floorImpact(s, kSteel, v0, integ).restitution;
      test::record(std::string("T1d_clamped_") + test::name(integ) + "_v" + std::to_string(v0), eMeasured);
      test::record(std::string("T1d_clamped_expected_v") + std::to_string(v0), e);
      EXPECT_NEAR(eMeasured, e, 3e-3);
    }
}

// T2: drop test with gravity (docs/MODEL.md §3 T2). Tsuji damping, so e = 0.7 at every impact speed.
TEST(T2DropTest, ImpactReboundAndStaticOverlap) {
  const Real H = 0.05, g = 9.81;
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    Scene s = test::flatFloorScene();
    s.model.damping = DampingMode::Tsuji;
    s.solver.integrator = integ;
    const test::Hertz hz = test::hertzWall(s, kSteel);
    const Real vImpact = std::sqrt(2 * g * H), tImpact = std::sqrt(2 * H / g);
    EXPECT_NEAR(vImpact, 0.99045, 1e-5);
    EXPECT_NEAR(tImpact, 0.10096, 1e-5);
    const Real dt = hz.contactTime(vImpact) / 50;
    s.solver.dt = dt;
    World w(s, InitialFill::Empty);
    const Real R = s.species[kSteel].diameter / 2;
    w.addBead(kSteel, Vec3(0.2, R + H, s.container.gap / 2));
    const auto& p = w.particles();
    // Impact: the first step with overlap. Free flight is exact (T6), so the speed there is g t, and the
    // analytic impact lies within the last step: time within dt, speed within g dt.
    Real vBefore = 0;
    while (p.pos[1][0] >= R && w.time() < 1) {
      vBefore = p.vel[1][0];
      w.step();
    }
    const std::string key = std::string("T2_") + test::name(integ);
    test::record(key + "_tImpact", w.time());
    test::record(key + "_vImpact", -vBefore);
    EXPECT_NEAR(w.time(), tImpact, dt);
    EXPECT_NEAR(-vBefore, vImpact, g * dt);
    // Rebound apex H1 = e^2 H = 24.50 mm. Tolerance (docs/MODEL.md §3 T2): 2 de (de = 2.1e-3, damped
    // worst case at N = 50, §2.3) plus the gravity-in-contact correction g t_c / v ~ 1e-3, relative.
    while (p.pos[1][0] < R) w.step();
    Real apex = 0;
    while (p.vel[1][0] > 0 || p.pos[1][0] < R + 1e-3) {
      w.step();
      apex = std::max(apex, p.pos[1][0] - R);
    }
    test::record(key + "_apex", apex);
    EXPECT_NEAR(apex, 0.49 * H, 0.49 * H * (2 * 2.1e-3 / 0.7 + 1e-3));
    EXPECT_NEAR(0.49 * H, 0.02450, 1e-6);
    // Settling: the bounces form a geometric series that ends (Zeno) after t0 (1 + 2e/(1 - e)) =
    // 0.57 s; at rest the overlap is (m g / K)^(2/3) = 1.021e-7 m, +-1 % (docs/MODEL.md §3 T2).
    w.advanceTo(test::slowBuild() ? 0.65 : 0.8);
    const Real deltaS = std::pow(test::massOf(s.species[kSteel]) * g / hz.K, 2.0 / 3.0);
    EXPECT_NEAR(deltaS, 1.021e-7, 1e-3 * 1.021e-7);
    test::record(key + "_staticOverlap", R - p.pos[1][0]);
    EXPECT_NEAR(R - p.pos[1][0], deltaS, 0.01 * deltaS);
    EXPECT_LT(std::abs(p.vel[1][0]), 1e-5);
  }
}

// T2 static overlap for plastic: placed touching the floor, settled for 20 ms (the contact oscillation
// at ~1e4 rad/s is damped within ~5 ms), overlap (m g / K)^(2/3) = 4.43e-8 m +-1 % (docs/MODEL.md §3 T2).
TEST(T2DropTest, PlasticStaticOverlap) {
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    Scene s = test::flatFloorScene();
    s.solver.integrator = integ;
    s.solver.dt = 1e-6;
    World w(s, InitialFill::Empty);
    const Real R = s.species[kPlastic].diameter / 2;
    w.addBead(kPlastic, Vec3(0.2, R, s.container.gap / 2));
    w.advanceTo(0.02);
    const test::Hertz hz = test::hertzWall(s, kPlastic);
    const Real deltaS = std::pow(test::massOf(s.species[kPlastic]) * 9.81 / hz.K, 2.0 / 3.0);
    EXPECT_NEAR(deltaS, 4.43e-8, 0.01 * 4.43e-8);
    test::record(std::string("T2_plastic_staticOverlap_") + test::name(integ), R - w.particles().pos[1][0]);
    EXPECT_NEAR(R - w.particles().pos[1][0], deltaS, 0.01 * deltaS);
  }
}

struct HeadOn {
  Real v1 = 0, v2 = 0;       // final x velocities
  Real maxMomentumError = 0; // max |P(t) - P(0)| / sum |m v| over every step
  Real contactTime = 0;
};

// Two beads on the x axis far from every wall, gravity off (docs/MODEL.md §3 T3), dt = t_c/50.
HeadOn headOn(Scene s, int a, Real va, int b, Real vb, Integrator integ) {
  s.model.gravity = 0;
  s.solver.integrator = integ;
  const test::Hertz hz = test::hertzPair(s, a, b);
  const Real dt = hz.contactTime(std::abs(va - vb)) / 50;
  s.solver.dt = dt;
  World w(s, InitialFill::Empty);
  const Real ra = s.species[a].diameter / 2, rb = s.species[b].diameter / 2;
  const Real gapStart = 3.3 * std::abs(va - vb) * dt;
  const Real y = 0.1, z = s.container.gap / 2;
  w.addBead(a, Vec3(0.2, y, z), Vec3(va, 0, 0));
  w.addBead(b, Vec3(0.2 + ra + rb + gapStart, y, z), Vec3(vb, 0, 0));
  const auto& p = w.particles();
  auto momentum = [&] { return p.mass[0] * p.vel[0][0] + p.mass[1] * p.vel[0][1]; };
  const Real P0 = momentum();
  // |P0| for the steel-plastic case; sum |m v| when the total is zero (steel-steel).
  const Real scale = p.mass[0] * std::abs(va) + p.mass[1] * std::abs(vb);
  HeadOn r;
  int inContact = 0, after = 0;
  bool started = false;
  for (int k = 0; k < 100000 && after < 50; ++k) {
    w.step();
    r.maxMomentumError = std::max(r.maxMomentumError, std::abs(momentum() - P0) / scale);
    if (p.pos[0][1] - p.pos[0][0] < ra + rb) {
      ++inContact;
      started = true;
    } else if (started) {
      ++after;
    }
  }
  EXPECT_EQ(after, 50) << w.abortReason();
  r.v1 = p.vel[0][0];
  r.v2 = p.vel[0][1];
  r.contactTime = inContact * dt;
  return r;
}

// v_s' = (m_s - e m_p) v/(m_s + m_p), v_p' = (1 + e) m_s v/(m_s + m_p) for v = 0.5 m/s.
Real postVelocity(const Scene& s, Real e, bool steel, Real ms = 0, Real mp = 0) {
  if (ms == 0) ms = test::massOf(s.species[kSteel]);
  if (mp == 0) mp = test::massOf(s.species[kPlastic]);
  return (steel ? ms - e * mp : (1 + e) * ms) * 0.5 / (ms + mp);
}

// With Table 1's masses (0.872 g, 0.093 g) the formula gives docs/MODEL.md §3 T3's numbers; the solver's
// masses (rho pi d^3/6, §1.2) differ by 4e-4, so the runs compare with the formula at those masses.
TEST(T3HeadOn, TableValues) {
  const Scene s = test::flatFloorScene();
  EXPECT_NEAR(postVelocity(s, 1, true, 0.872e-3, 0.093e-3), 0.403627, 1e-6);
  EXPECT_NEAR(postVelocity(s, 1, false, 0.872e-3, 0.093e-3), 0.903627, 1e-6);
  // docs/MODEL.md §1.5's 0.7804 is sqrt(0.70 * 0.87) = 0.780385 unrounded.
  const Real e = std::sqrt(0.70 * 0.87);
  EXPECT_NEAR(postVelocity(s, e, true, 0.872e-3, 0.093e-3), 0.414209, 1e-6);
  EXPECT_NEAR(postVelocity(s, e, false, 0.872e-3, 0.093e-3), 0.804402, 1e-6);
  EXPECT_NEAR(0.872e-3 * 0.5, 4.36e-4, 1e-12);
}

// T3: steel at +0.5 m/s hits plastic at rest. Momentum 4.36e-4 kg m/s conserved to 1e-12 relative at
// every step (antisymmetric pair forces, linear invariants of both schemes). Velocity tolerance de v
// with de = 4e-5 (elastic) and 3e-3 (damped, as T1 (b)) at N = 50 (docs/MODEL.md §3 T3, §2.3).
TEST(T3HeadOn, SteelOnPlastic) {
  for (Integrator integ : kBoth) {
    SCOPED_TRACE(test::name(integ));
    {
      Scene s = test::flatFloorScene();
      for (Species& sp : s.species) sp.restitution = 1;
      const HeadOn r = headOn(s, kSteel, 0.5, kPlastic, 0, integ);
      const std::string key = std::string("T3_e1_") + test::name(integ);
      test::record(key + "_vs", r.v1);
      test::record(key + "_vp", r.v2);
      test::record(key + "_dP", r.maxMomentumError);
      test::record(key + "_tc", r.contactTime);
      EXPECT_LT(r.maxMomentumError, 1e-12);
      EXPECT_NEAR(r.v1, postVelocity(s, 1, true), 4e-5 * 0.5);
      EXPECT_NEAR(r.v2, postVelocity(s, 1, false), 4e-5 * 0.5);
      const test::Hertz hz = test::hertzPair(s, kSteel, kPlastic);
      const Real tc = hz.contactTime(0.5);
      EXPECT_NEAR(tc, 5.2875e-5, 5e-4 * 5.2875e-5);
      EXPECT_NEAR(hz.maxOverlap(0.5), 8.982e-6, 5e-4 * 8.982e-6);
      EXPECT_NEAR(r.contactTime, tc, 2 * tc / 50 + 1e-3 * tc);
    }
    {
      // Geometric mixing sqrt(0.70 * 0.87) = 0.7804, calibrated at the impact speed 0.5 m/s.
      Scene s = test::flatFloorScene();
      const HeadOn r = headOn(s, kSteel, 0.5, kPlastic, 0, integ);
      const std::string key = std::string("T3_e07804_") + test::name(integ);
      test::record(key + "_vs", r.v1);
      test::record(key + "_vp", r.v2);
      test::record(key + "_dP", r.maxMomentumError);
      EXPECT_LT(r.maxMomentumError, 1e-12);
      EXPECT_NEAR(r.v1, postVelocity(s, std::sqrt(0.70 * 0.87), true), 3e-3 * 0.5);
      EXPECT_NEAR(r.v2, postVelocity(s, std::sqrt(0.70 * 0.87), false), 3e-3 * 0.5);
    }
  }
}

// T3: steel-steel at +-0.25 m/s with e = 1: the velocities swap; t_c = 2.0477e-5 s
// (docs/MODEL.md §3 T3). Tolerances as SteelOnPlastic (elastic).
TEST(T3HeadOn, SteelSteelSwap) {
  for (Integrator integ : kBoth) {
    SCOPED_TRACE(test::name(integ));
    Scene s = test::flatFloorScene();
    for (Species& sp : s.species) sp.restitution = 1;
    const HeadOn r = headOn(s, kSteel, 0.25, kSteel, -0.25, integ);
    test::record(std::string("T3_ss_") + test::name(integ) + "_v1", r.v1);
    test::record(std::string("T3_ss_") + test::name(integ) + "_tc", r.contactTime);
    EXPECT_NEAR(r.v1, -0.25, 4e-5 * 0.5);
    EXPECT_NEAR(r.v2, 0.25, 4e-5 * 0.5);
    const Real tc = test::hertzPair(s, kSteel, kSteel).contactTime(0.5);
    EXPECT_NEAR(tc, 2.0477e-5, 5e-4 * 2.0477e-5);
    EXPECT_NEAR(r.contactTime, tc, 2 * tc / 50 + 1e-3 * tc);
    EXPECT_LT(r.maxMomentumError, 1e-12);
  }
}

}  // namespace
}  // namespace saw
