// The runtime monitor (docs/MODEL.md §2.5): unresolved contacts, runaway energy, huge overlaps and NaN stop
// the run cleanly with a message naming the cause and what to change, and the state stays finite
// (except in the NaN case, which is the guard of last resort).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kSteel;

bool stateFinite(const World& w) {
  const Particles& p = w.particles();
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!std::isfinite(p.pos[c][i]) || !std::isfinite(p.vel[c][i]) || !std::isfinite(p.omega[c][i])) return false;
  return true;
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// Steps until the monitor stops the run; returns the number of steps taken.
long runUntilAbort(World& w, long maxSteps) {
  long k = 0;
  while (!w.aborted() && k < maxSteps) {
    w.step();
    ++k;
  }
  return k;
}

// After an abort, step() is a no-op: time, step count and state hash stay put.
void expectFrozen(World& w) {
  const auto h = w.stateHash();
  const Real t = w.time();
  w.step();
  w.advanceTo(t + 1);
  EXPECT_EQ(w.stateHash(), h);
  EXPECT_EQ(w.time(), t);
}

// Real steel moduli at dt = 1e-4 s: a steel-steel contact at 1 m/s lasts 1.8e-5 s, 0.2 steps
// (docs/MODEL.md §2.4; the a-priori check would refuse, allowUnresolved overrides it). The first sampled
// overlap is ~50 um (v dt) against a Hertz peak of 3.5 um, the force kicks the beads to ~100 m/s in one
// step (energy created, §2.3). Without the guard they would fly through the walls or keep gaining
// energy until the state overflows; the monitor must stop the run before any NaN reaches the state.
TEST(RuntimeMonitor, UnresolvedContactsStopCleanly) {
  for (Integrator integ : {Integrator::Gear5, Integrator::Verlet}) {
    SCOPED_TRACE(test::name(integ));
    Scene s = test::flatFloorScene();
    s.solver.integrator = integ;
    s.solver.dt = 1e-4;
    s.solver.allowUnresolved = true;
    World w(s, InitialFill::Empty);
    EXPECT_TRUE(w.stability().refuse()) << "the a-priori check must flag this scene";
    const Real z = s.container.gap / 2;
    w.addBead(kSteel, Vec3(0.2, 0.05, z), Vec3(0.5, 0, 0));
    w.addBead(kSteel, Vec3(0.2 + 6e-3 + 2e-5, 0.05, z), Vec3(-0.5, 0, 0));
    runUntilAbort(w, 1000);
    ASSERT_TRUE(w.aborted());
    const std::string why = w.abortReason();
    EXPECT_TRUE(contains(why, "blow-up") || contains(why, "overlap")) << why;
    EXPECT_TRUE(contains(why, "dt") || contains(why, "stiff")) << "the message must say what to change: " << why;
    EXPECT_TRUE(stateFinite(w));
    expectFrozen(w);
  }
}

// Far too soft (E'_cap = 1 kPa): a steel bead landing at 1 m/s would reach delta_max = (5/4 m v^2/K)^(2/5)
// ~ 12 mm = 2 d. Without the guard the bead would sink through the floor's line into the geometry's far
// side (Hertz small-strain picture meaningless beyond ~1 %, §2.5); the monitor stops at
// solver.maxOverlapAbort = 10 % of d.
TEST(RuntimeMonitor, HugeOverlapStops) {
  Scene s = test::flatFloorScene();
  s.solver.stiffnessCap = 1e3;
  s.solver.dt = 1e-5;
  s.solver.allowUnresolved = true;
  World w(s, InitialFill::Empty);
  w.addBead(kSteel, Vec3(0.2, 3e-3 + 1e-4, s.container.gap / 2), Vec3(0, -1, 0));
  runUntilAbort(w, 10000);
  ASSERT_TRUE(w.aborted());
  EXPECT_TRUE(contains(w.abortReason(), "overlap")) << w.abortReason();
  EXPECT_TRUE(stateFinite(w));
  EXPECT_LT(3e-3 - w.particles().pos[1][0], 0.2 * 6e-3) << "stopped soon after crossing 10 % of d";
  expectFrozen(w);
}

// A non-finite velocity (here planted directly, as corrupted input or an overflow would leave it).
// Without the guard the NaN would spread to every bead it touches and into the output; the monitor
// stops at the first non-finite velocity and names it.
TEST(RuntimeMonitor, NanIsCaught) {
  Scene s = test::flatFloorScene();
  s.solver.dt = 1e-6;
  World w(s, InitialFill::Empty);
  w.addBead(kSteel, Vec3(0.2, 0.05, s.container.gap / 2));
  w.addBead(kSteel, Vec3(0.1, 0.05, s.container.gap / 2), Vec3(std::nan(""), 0, 0));
  runUntilAbort(w, 10);
  ASSERT_TRUE(w.aborted());
  EXPECT_TRUE(contains(w.abortReason(), "NaN")) << w.abortReason();
  expectFrozen(w);
}

// Two beads at the same centre have no contact normal (0/0). The pair kernel skips such a pair
// instead of producing a NaN force, so the run goes on with finite state.
TEST(RuntimeMonitor, CoincidentCentresGiveNoNan) {
  Scene s = test::flatFloorScene();
  s.solver.dt = 1e-6;
  World w(s, InitialFill::Empty);
  w.addBead(kSteel, Vec3(0.2, 0.05, s.container.gap / 2));
  w.addBead(kSteel, Vec3(0.2, 0.05, s.container.gap / 2));
  runUntilAbort(w, 10);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_TRUE(stateFinite(w));
}

// A resolved run (50 steps per collision) is not stopped and reports its diagnostics.
TEST(RuntimeMonitor, ResolvedRunIsNotStopped) {
  Scene s = test::flatFloorScene();
  s.solver.dt = test::hertzWall(s, kSteel).contactTime(0.5) / 50;
  World w(s, InitialFill::Empty);
  w.addBead(kSteel, Vec3(0.2, 3e-3 + 1e-5, s.container.gap / 2), Vec3(0, -0.5, 0));
  for (int k = 0; k < 2000; ++k) w.step();
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_GT(w.diagnostics().maxOverlapOverD, 0);
  // The wall contact began at ~0.5 m/s: its steps-per-collision estimate is ~50 (t_c(v) with v the
  // approach speed at onset).
  EXPECT_NEAR(w.diagnostics().minStepsPerCollision, 50, 5);
}

}  // namespace
}  // namespace saw
