// The linear spring-dashpot normal law with the Cundall-Strack tangential spring (model.normal: hooke,
// model.tangential / wall_tangential: cundall_strack; LIGGGHTS `model hooke tangential history`), through
// World: its stiffness from the materials, its fixed contact time pi / sqrt(k/m* - (gamma/2m*)^2) at every
// impact speed (pi sqrt(m*/k) without damping) and its restitution e, at the floor and between two beads.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/contact_params.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kPlastic;
using test::kSteel;

// LIGGGHTS' hooke constants from the materials, computed here (not by the solver): k_n = 16/15 sqrt(R*) E*
// (15 m* V^2 / (16 sqrt(R*) E*))^(1/5), gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)).
struct Linear {
  Real m = 0, k = 0, gamma = 0;
  Real contactTime() const { return kPi / std::sqrt(k / m - (gamma / (2 * m)) * (gamma / (2 * m))); }
};
Linear linear(Real mEff, Real rEff, Real modulus, Real e, Real speed) {
  Linear l;
  l.m = mEff;
  l.k = 16.0 / 15.0 * std::sqrt(rEff) * modulus *
        std::pow(15 * mEff * speed * speed / (16 * std::sqrt(rEff) * modulus), 0.2);
  const Real ln = std::log(e);
  l.gamma = e < 1 ? std::sqrt(4 * mEff * l.k / (1 + (kPi / ln) * (kPi / ln))) : 0;
  return l;
}

Scene hookeScene(Real restitution) {
  Scene s = test::flatFloorScene();
  s.model.normal = NormalLaw::Hooke;
  s.model.tangential = TangentialLaw::CundallStrack;
  s.model.wallTangential = WallTangentialLaw::CundallStrack;
  s.model.gravity = 0;
  s.model.clampAttractive = false;  // the dashpot's pull at the end of the contact is part of the analytic law
  s.solver.integrator = Integrator::Verlet;
  for (Species& sp : s.species) sp.restitution = restitution;
  s.container.wallRestitution = restitution;
  return s;
}

struct Impact {
  Real restitution = 0, contactTime = 0;
};

// A steel bead at v0 normal to the floor, dt = t_c / 500; the contact time from the interpolated zero
// crossings of the overlap (error O(dt^2)), the restitution from the velocity 20 steps after separation.
Impact floorImpact(Real e, Real v0) {
  Scene s = hookeScene(e);
  const test::Hertz hz = test::hertzWall(s, kSteel);
  const Linear l = linear(hz.mEff, hz.rEff, hz.modulus, e, s.model.calibrationSpeed);
  const Real dt = l.contactTime() / 500;
  s.solver.dt = dt;
  World w(s, InitialFill::Empty);
  const Real R = s.species[kSteel].diameter / 2;
  w.addBead(kSteel, Vec3(0.2, R + 3.3 * v0 * dt, s.container.gap / 2), Vec3(0, -v0, 0));
  Impact r;
  int after = 0;
  bool started = false;
  Real prev = R - w.particles().pos[1][0], tStart = 0, tEnd = 0;
  for (int k = 0; k < 100000 && after < 20; ++k) {
    w.step();
    const Real overlap = R - w.particles().pos[1][0];
    if (overlap > 0) {
      if (!started) tStart = w.time() - dt * overlap / (overlap - prev);
      started = true;
    } else if (started) {
      if (after == 0) tEnd = w.time() - dt * overlap / (overlap - prev);
      ++after;
    }
    prev = overlap;
  }
  EXPECT_EQ(after, 20) << "the bead did not separate. " << w.abortReason();
  r.contactTime = tEnd - tStart;
  r.restitution = w.particles().vel[1][0] / v0;
  return r;
}

// The solver's constants are the closed forms (to rounding, 1e-12).
TEST(HookeLaw, StiffnessAndDampingFromTheMaterials) {
  const Scene s = hookeScene(0.7);
  const ContactTable t = buildContactTable(s);
  const test::Hertz pair = test::hertzPair(s, kSteel, kPlastic), wall = test::hertzWall(s, kSteel);
  const Linear lp = linear(pair.mEff, pair.rEff, pair.modulus, 0.7, 0.5), lw = linear(wall.mEff, wall.rEff, wall.modulus, 0.7, 0.5);
  EXPECT_NEAR(t.of(kSteel, kPlastic).linearStiffness, lp.k, 1e-12 * lp.k);
  EXPECT_NEAR(t.of(kSteel, kPlastic).linearDamping, lp.gamma, 1e-12 * lp.gamma);
  EXPECT_NEAR(t.wall[kSteel].linearStiffness, lw.k, 1e-12 * lw.k);
  // The contact time the step-size check uses is Hooke's, the same at every speed.
  EXPECT_NEAR(t.wall[kSteel].contactTime(0.1), lw.contactTime(), 1e-12 * lw.contactTime());
  EXPECT_EQ(t.wall[kSteel].contactTime(0.1), t.wall[kSteel].contactTime(2.0));
}

// Undamped (e = 1): t_c = pi sqrt(m/k) at every impact speed and e = 1. Velocity Verlet on a linear
// oscillator has a phase error (omega dt)^2 / 24 = 1.6e-6 at 500 steps per contact, the interpolated
// crossings O(dt^2) of t_c: 1e-4 for both.
TEST(HookeLaw, ElasticContactTimeIsPiOverOmega) {
  const Scene s = hookeScene(1.0);
  const test::Hertz hz = test::hertzWall(s, kSteel);
  const Real tc = kPi * std::sqrt(hz.mEff / linear(hz.mEff, hz.rEff, hz.modulus, 1.0, 0.5).k);
  for (const Real v0 : {0.1, 0.5, 2.0}) {
    SCOPED_TRACE(::testing::Message() << "v0=" << v0);
    const Impact r = floorImpact(1.0, v0);
    test::record("Hooke_elastic_tc_over_expected", r.contactTime / tc);
    EXPECT_NEAR(r.contactTime, tc, 1e-4 * tc);
    EXPECT_NEAR(r.restitution, 1.0, 1e-4);
  }
}

// Damped (e = 0.7, 0.3): t_c = pi / sqrt(k/m - (gamma/2m)^2) and the rebound speed e v0 at every speed.
// Velocity Verlet evaluates the dashpot with the velocity of the half kick, a lag that shifts the end of
// the contact by a fraction of a step growing with the damping (0.5 dt at e = 0.3): t_c within one step
// (dt = t_c / 500, 2e-3 t_c); the rebound speed within 1e-3 e.
TEST(HookeLaw, DampedContactGivesTheRestitutionAtEverySpeed) {
  for (const Real e : {0.7, 0.3})
    for (const Real v0 : {0.1, 0.5, 2.0}) {
      SCOPED_TRACE(::testing::Message() << "e=" << e << " v0=" << v0);
      const Scene s = hookeScene(e);
      const test::Hertz hz = test::hertzWall(s, kSteel);
      const Real tc = linear(hz.mEff, hz.rEff, hz.modulus, e, 0.5).contactTime();
      const Impact r = floorImpact(e, v0);
      test::record("Hooke_damped_e_over_expected", r.restitution / e);
      EXPECT_NEAR(r.restitution, e, 1e-3 * e);
      EXPECT_NEAR(r.contactTime, tc, tc / 500);
    }
}

// Two beads head-on (steel at 0.5 m/s onto plastic at rest, e = 0.7): momentum kept, the post-collision
// velocities of e between the pair's m*, and the contact time of the pair's k and m*. Contact time
// counted in steps of dt = t_c / 500: 2 dt.
TEST(HookeLaw, HeadOnPairGivesTheRestitution) {
  const Real e = 0.7, v = 0.5;
  Scene s = hookeScene(e);
  const test::Hertz hz = test::hertzPair(s, kSteel, kPlastic);
  const Linear l = linear(hz.mEff, hz.rEff, hz.modulus, e, 0.5);
  const Real dt = l.contactTime() / 500;
  s.solver.dt = dt;
  World w(s, InitialFill::Empty);
  const Real ra = s.species[kSteel].diameter / 2, rb = s.species[kPlastic].diameter / 2;
  w.addBead(kSteel, Vec3(0.2, 0.1, s.container.gap / 2), Vec3(v, 0, 0));
  w.addBead(kPlastic, Vec3(0.2 + ra + rb + 3.3 * v * dt, 0.1, s.container.gap / 2), Vec3(0, 0, 0));
  const auto& p = w.particles();
  int inContact = 0, after = 0;
  for (int k = 0; k < 100000 && after < 20; ++k) {
    w.step();
    if (p.pos[0][1] - p.pos[0][0] < ra + rb)
      ++inContact;
    else if (inContact > 0)
      ++after;
  }
  ASSERT_EQ(after, 20) << w.abortReason();
  const Real ms = test::massOf(s.species[kSteel]), mp = test::massOf(s.species[kPlastic]);
  EXPECT_NEAR(p.vel[0][0], (ms - e * mp) * v / (ms + mp), 1e-3 * v);
  EXPECT_NEAR(p.vel[0][1], (1 + e) * ms * v / (ms + mp), 1e-3 * v);
  EXPECT_NEAR(inContact * dt, l.contactTime(), 2 * dt);
}

}  // namespace
}  // namespace saw
