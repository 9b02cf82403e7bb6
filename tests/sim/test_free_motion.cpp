// Free flight, energy conservation and the drive through World::step: docs/MODEL.md §3 T6 (free flight is
// exact), T7 (elastic energy conservation), T8 (the analytic drive) and T9 (lift-off phase).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sim/drive.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kPlastic;
using test::kSteel;

constexpr Integrator kBoth[] = {Integrator::Gear5, Integrator::Verlet};

// T6: y = y0 + v0 t - g t^2/2, x = x0 + u0 t, spin unchanged, after 1e5 steps. Both schemes are exact
// for quadratic trajectories (Gear: r2 = -g dt^2/2 at start), so only round-off remains (docs/MODEL.md §3
// T6: "about 1e-12 relative"). The bound used is that of n rounded additions to a coordinate of size
// |x|: n eps/2 |x| (1.4e-12 m for n = 1e5 and x = 0.13 m: the same increment is rounded the same way
// every step, so the errors add up linearly rather than as a random walk).
TEST(T6FreeFlight, ExactUnderGravity) {
  for (Integrator integ : kBoth) {
    SCOPED_TRACE(test::name(integ));
    Scene s = test::flatFloorScene(Dimension::Slab);
    s.model.damping = DampingMode::PaperLiteral;  // no contacts: skip the damping calibration at load
    s.solver.integrator = integ;
    s.solver.dt = 1e-6;
    World w(s, InitialFill::Empty);
    const Vec3 x0(0.1, 0.1, s.container.gap / 2), v0(0.3, 0.5, 0), w0(12, -7, 50);
    w.addBead(kSteel, x0, v0, w0);
    const long n = test::slowBuild() ? 10000 : 100000;
    for (long k = 0; k < n; ++k) w.step();
    const Real t = n * s.solver.dt, g = s.model.gravity;
    EXPECT_DOUBLE_EQ(w.time(), t);
    const auto& p = w.particles();
    const Real roundOff = n * 0.5 * std::numeric_limits<Real>::epsilon();
    const Real xe = x0.x() + v0.x() * t, ye = x0.y() + v0.y() * t - 0.5 * g * t * t;
    test::record(std::string("T6_") + test::name(integ) + "_dx", p.pos[0][0] - xe);
    test::record(std::string("T6_") + test::name(integ) + "_dy", p.pos[1][0] - ye);
    EXPECT_NEAR(p.pos[0][0], xe, roundOff * std::abs(xe));
    EXPECT_NEAR(p.pos[1][0], ye, roundOff * std::max(std::abs(ye), x0.y()));
    EXPECT_EQ(p.pos[2][0], x0.z());
    EXPECT_NEAR(p.vel[0][0], v0.x(), roundOff * v0.norm());
    EXPECT_NEAR(p.vel[1][0], v0.y() - g * t, roundOff * v0.norm());
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.omega[c][0], w0[c]);
  }
}

// T7 (a): one elastic steel bead bouncing on the PMMA floor from H = 1 mm, 50 bounces, dt = t_c/50
// (t_c = 1.222e-4 s at the impact speed). |dE/E| <= 1e-3 at 50 steps per collision, E measured from
// the floor contact height (m g H), as in docs/MODEL.md §3 T7 (a).
TEST(T7Energy, ElasticBounces) {
  const int bounces = test::slowBuild() ? 10 : 50;
  for (Integrator integ : test::heavyIntegrators()) {
    SCOPED_TRACE(test::name(integ));
    Scene s = test::flatFloorScene();
    s.species[kSteel].restitution = 1;
    s.solver.integrator = integ;
    const Real H = 1e-3, g = s.model.gravity;
    const test::Hertz hz = test::hertzWall(s, kSteel);
    const Real tc = hz.contactTime(std::sqrt(2 * g * H));
    EXPECT_NEAR(tc, 1.222e-4, 1e-3 * 1.222e-4);
    s.solver.dt = tc / 50;
    World w(s, InitialFill::Empty);
    const Real R = s.species[kSteel].diameter / 2;
    w.addBead(kSteel, Vec3(0.2, R + H, s.container.gap / 2));
    const auto& p = w.particles();
    const Real E0 = w.containerFrameEnergy(), scale = p.mass[0] * g * H;
    int count = 0, after = 0;
    bool inContact = false;
    while (count < bounces || after < 50) {
      w.step();
      const bool now = p.pos[1][0] < R;
      if (inContact && !now) ++count;
      inContact = now;
      after = (count >= bounces && !now) ? after + 1 : 0;
      ASSERT_LT(w.time(), 2.0);
    }
    test::record(std::string("T7a_") + test::name(integ) + "_dE", (w.containerFrameEnergy() - E0) / scale);
    EXPECT_LT(std::abs(w.containerFrameEnergy() - E0) / scale, 1e-3);
  }
}

// T7 (b): 60 beads (30 steel + 30 plastic, 6 x 10 lattice) in a closed 8.6 cm x 5 cm box, no gravity, no friction,
// e = 1. E includes (2/5) K delta^(5/2). Bound (docs/MODEL.md §3 T7 (b)): |dE/E| <= n_coll * 2 * 4e-5 at
// N = 50; we count contact onsets (pairs and walls) and also require |dE/E| <= 1e-3 absolutely.
TEST(T7Energy, ClosedBoxOfBeads) {
  Scene s = test::flatFloorScene();
  s.model.gravity = 0;
  test::removeFriction(s);
  for (Species& sp : s.species) sp.restitution = 1;
  s.container.teeth = 2;
  s.container.height = 0.05;
  // Steel-steel contacts capped at E' = 6.6e9 Pa, the suggested production setting (docs/MODEL.md §2.6),
  // so that dt for 50 steps per collision stays ~1e-6 s.
  s.solver.stiffnessCap = 6.6e9;
  const Real vmax = 1.0;  // relative speeds stay below 2 x 0.4 m/s
  Real dt = 1;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      test::Hertz hz = test::hertzPair(s, i, j);
      hz.modulus = std::min(hz.modulus, s.solver.stiffnessCap);
      hz.K = 4.0 / 3.0 * hz.modulus * std::sqrt(hz.rEff);
      dt = std::min(dt, hz.contactTime(vmax) / 50);
    }
    dt = std::min(dt, test::hertzWall(s, i).contactTime(vmax) / 50);
  }
  s.solver.dt = dt;
  World w(s, InitialFill::Empty);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<Real> u(-0.4, 0.4);
  const Real d = 6e-3, spacing = 1.3 * d;
  int placed = 0;
  for (int row = 0; row < 6; ++row)
    for (int col = 0; col < 10; ++col) {
      const Vec3 pos(0.005 + col * spacing, 0.006 + row * spacing, s.container.gap / 2);
      w.addBead(placed++ % 2, pos, Vec3(u(rng), u(rng), 0));
    }
  ASSERT_EQ(placed, 60);
  const auto& p = w.particles();
  const Real E0 = w.containerFrameEnergy();
  const int n = static_cast<int>(p.size());
  std::vector<char> touching(static_cast<std::size_t>(n) * (n + 1), 0);
  long onsets = 0;
  const long steps = test::slowBuild() ? 12000 : 30000;
  for (long k = 0; k < steps; ++k) {
    w.step();
    ASSERT_FALSE(w.aborted()) << w.abortReason();
    // Contact onsets: bead pairs, plus each bead against any wall (index n).
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const Real dx = p.pos[0][i] - p.pos[0][j], dy = p.pos[1][i] - p.pos[1][j];
        const Real r = p.radius[i] + p.radius[j];
        const bool now = dx * dx + dy * dy < r * r;
        char& was = touching[static_cast<std::size_t>(i) * (n + 1) + j];
        if (now && !was) ++onsets;
        was = now;
      }
      const Real x = p.pos[0][i], y = p.pos[1][i], r = p.radius[i];
      const bool wall = x < r || x > 2 * 0.043 - r || y < r || y > 0.05 - r;
      char& was = touching[static_cast<std::size_t>(i) * (n + 1) + n];
      if (wall && !was) ++onsets;
      was = wall;
    }
  }
  const Real rel = std::abs(w.containerFrameEnergy() - E0) / E0;
  test::record("T7b_dE", (w.containerFrameEnergy() - E0) / E0);
  test::record("T7b_onsets", static_cast<double>(onsets));
  EXPECT_GT(onsets, test::slowBuild() ? 10 : 50) << "too few collisions for a meaningful test";
  EXPECT_LT(rel, onsets * 2 * 4e-5);
  EXPECT_LT(rel, 1e-3);
}

// T8: the analytic drive (docs/MODEL.md §1.8, §3 T8): a0 = x0 omega^2, Gamma, V_max; X(0) = -x0, V(0) = 0;
// after n periods X, V and A return to their start values within 1e-12 (relative to x0, V_max, a0),
// for n up to 1000: no secular drift.
TEST(T8Drive, AnalyticValuesAndPeriodicity) {
  struct Case {
    Real f, x0, a0, gamma, vmax;
  };
  const Case cases[] = {{15, 5e-3, 44.4132, 4.5273, 0.471239}, {10, 1e-2, 39.4784, 4.0243, 0.628319},
                        {5.7, 1e-2, 12.8265, 1.3075, 0.358142}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.f);
    for (DriveDirection dir : {DriveDirection::Horizontal, DriveDirection::Vertical}) {
      Drive d;
      d.direction = dir;
      d.frequency = c.f;
      d.amplitude = c.x0;
      const int axis = dir == DriveDirection::Horizontal ? 0 : 1;
      EXPECT_NEAR(c.x0 * std::pow(2 * kPi * c.f, 2), c.a0, 1e-4);
      EXPECT_NEAR(driveGamma(d, 9.81), c.gamma, 1e-4);
      EXPECT_NEAR(drivePeakSpeed(d), c.vmax, 1e-6);
      const DriveState s0 = driveAt(d, 0);
      EXPECT_EQ(s0.displacement[axis], -c.x0);
      EXPECT_EQ(s0.velocity[axis], 0);
      EXPECT_EQ(s0.displacement[1 - axis], 0);
      // Peak values a quarter and a half period in.
      EXPECT_NEAR(driveAt(d, 0.25 / c.f).velocity[axis], c.vmax, 1e-6);
      EXPECT_NEAR(driveAt(d, 0.5 / c.f).acceleration[axis], -c.a0, 1e-4);
      EXPECT_NEAR(driveAt(d, 0.5 / c.f).displacement[axis], c.x0, 1e-15);
      const Real a0 = c.x0 * std::pow(2 * kPi * c.f, 2);
      for (int n : {1, 10, 100, 1000}) {
        const DriveState s = driveAt(d, n / c.f);
        EXPECT_NEAR(s.displacement[axis], -c.x0, 1e-12 * c.x0) << n;
        EXPECT_NEAR(s.velocity[axis], 0, 1e-12 * c.vmax) << n;
        EXPECT_NEAR(s.acceleration[axis], a0, 1e-12 * a0) << n;
      }
      // Settling (t < 0): the container rests at X = -x0, continuous with t = 0.
      EXPECT_EQ(driveAt(d, -0.1).displacement[axis], -c.x0);
      EXPECT_EQ(driveAt(d, -0.1).velocity[axis], 0);
      EXPECT_EQ(driveAt(d, -0.1).acceleration[axis], 0);
    }
  }
}

// T8 through the solver: a free bead (gravity off) that starts at rest with the container must stay at
// rest in the lab frame, x_c + X(t) = const, for 20 periods at 15 Hz / 5 mm. The pseudo-force -m A(t)
// integrated from V(0) = 0 has no drift; a start-up error of A(0) (a0 dt/2 in the velocity) or an
// integrated container would show up as a linear drift (docs/MODEL.md §3 T8). With dt = 1e-5 s the
// discretisation error of the forced motion is x0 (omega dt)^2/12 = 4e-10 m for Verlet (less for
// Gear), so 1e-9 m is the bound.
TEST(T8Drive, FreeBeadStaysAtRestInTheLab) {
  for (DriveDirection dir : {DriveDirection::Horizontal, DriveDirection::Vertical})
    for (Integrator integ : kBoth) {
      SCOPED_TRACE(::testing::Message() << test::name(integ) << (dir == DriveDirection::Vertical ? " vertical" : " horizontal"));
      Scene s = test::flatFloorScene();
      s.model.damping = DampingMode::PaperLiteral;  // no contacts: skip the damping calibration at load
      s.model.gravity = 0;
      s.drive.direction = dir;
      s.drive.frequency = 15;
      s.drive.amplitude = 5e-3;
      s.solver.integrator = integ;
      s.solver.dt = 1e-5;
      World w(s, InitialFill::Empty);
      const Vec3 x0(0.2, 0.1, s.container.gap / 2);
      w.addBead(kPlastic, x0);
      const int axis = dir == DriveDirection::Horizontal ? 0 : 1;
      const Real lab0 = x0[axis] + driveAt(s.drive, 0).displacement[axis];
      const int periods = test::slowBuild() ? 5 : 20;
      const long steps = std::lround(periods / s.drive.frequency / s.solver.dt);
      Real maxErr = 0;
      for (long k = 0; k < steps; ++k) {
        w.step();
        const Real lab = w.particles().pos[axis][0] + driveAt(s.drive, w.time()).displacement[axis];
        maxErr = std::max(maxErr, std::abs(lab - lab0));
      }
      test::record(std::string("T8_") + test::name(integ) + (dir == DriveDirection::Vertical ? "_vertical" : "_horizontal"), maxErr);
      EXPECT_LT(maxErr, 1e-9);
    }
}

// T8 after settling: the world starts at t = -settleTime with the container at rest, and the drive
// switches on at t = 0 (A jumps from 0 to a0). The step ending at t = 0 must use A(0-) = 0 and the
// next one A(0+); either way round the free bead picks up a0 dt/2 and drifts (1.5e-3 m over 20
// periods at dt = 1e-5 s). Bound as FreeBeadStaysAtRestInTheLab.
TEST(T8Drive, FreeBeadAfterSettling) {
  for (Integrator integ : kBoth) {
    SCOPED_TRACE(test::name(integ));
    Scene s = test::flatFloorScene();
    s.model.damping = DampingMode::PaperLiteral;  // no contacts: skip the damping calibration at load
    s.model.gravity = 0;
    s.drive.frequency = 15;
    s.drive.amplitude = 5e-3;
    s.solver.integrator = integ;
    s.solver.dt = 1e-5;
    s.solver.settleTime = 0.01;
    World w(s, InitialFill::RandomLattice);  // species counts are 0: no lattice beads
    ASSERT_LT(w.time(), 0);
    const Vec3 x0(0.2, 0.1, s.container.gap / 2);
    w.addBead(kPlastic, x0);
    const Real lab0 = x0.x() + driveAt(s.drive, 0).displacement.x();
    Real maxErr = 0;
    const Real tEnd = (test::slowBuild() ? 5 : 20) / s.drive.frequency;
    while (w.time() < tEnd) {
      w.step();
      maxErr = std::max(maxErr, std::abs(w.particles().pos[0][0] + driveAt(s.drive, w.time()).displacement.x() - lab0));
    }
    test::record(std::string("T8_settled_") + test::name(integ), maxErr);
    EXPECT_LT(maxErr, 1e-9);
  }
}

// T9: a bead resting on a vertically shaken floor (15 Hz, 5 mm, Gamma = 4.53) loses contact at the
// first omega t with A = -g: arccos(-1/Gamma) = 1.79351 rad, t = 19.030 ms. Detected as the first step
// after t = 0 whose floor force (bead force minus gravity and pseudo-force) is zero. Tolerance "a few
// t_c + dt" (docs/MODEL.md §3 T9): 3 t_c(0.1 m/s) + dt = 0.4 ms, < 1 % of the 66.7 ms period.
TEST(T9LiftOff, FirstContactLossPhase) {
  struct Case {
    Real f, x0, t;
  };
  const Case cases[] = {{15, 5e-3, 0.019030}, {10, 1e-2, 0.028997}, {5.7, 1e-2, 0.068173}};
  for (Integrator integ : test::heavyIntegrators())
    for (const Case& c : cases) {
      if (test::slowBuild() && c.f != 15) continue;  // slow builds: the Figs. 2-4 drive only
      SCOPED_TRACE(::testing::Message() << test::name(integ) << " f=" << c.f);
      Scene s = test::flatFloorScene();
      s.drive.direction = DriveDirection::Vertical;
      s.drive.frequency = c.f;
      s.drive.amplitude = c.x0;
      s.solver.integrator = integ;
      s.solver.dt = 1e-6;
      const Real g = s.model.gravity;
      const Real w0 = 2 * kPi * c.f, gamma = c.x0 * w0 * w0 / g;
      EXPECT_NEAR(std::acos(-1 / gamma) / w0, c.t, 1e-6);
      World w(s, InitialFill::Empty);
      const Real R = s.species[kSteel].diameter / 2;
      const Real deltaS = std::pow(test::massOf(s.species[kSteel]) * g / test::hertzWall(s, kSteel).K, 2.0 / 3.0);
      w.addBead(kSteel, Vec3(0.2, R - deltaS, s.container.gap / 2));
      const auto& p = w.particles();
      Real tLift = -1;
      while (w.time() < 1.5 * c.t) {
        w.step();
        const Real body = p.mass[0] * (-g - driveAt(s.drive, w.time()).acceleration.y());
        if (p.force[1][0] - body <= 0) {
          tLift = w.time();
          break;
        }
      }
      const Real tol = 3 * test::hertzWall(s, kSteel).contactTime(0.1) + s.solver.dt;
      test::record(std::string("T9_") + test::name(integ) + "_f" + std::to_string(c.f), tLift);
      EXPECT_NEAR(tLift, c.t, tol);
    }
}

}  // namespace
}  // namespace saw
