// Bead accounting with open gates and the inlet on: initial + inserted = exited + inside, every step.
#include <gtest/gtest.h>

#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

int exitedTotal(const BeadCounts& c) {
  return c.exited[0][0] + c.exited[0][1] + c.exited[1][0] + c.exited[1][1] + c.exitedOther;
}

// The paper's cell (sawtooth, drive 15 Hz / 5 mm), softened to dt = 1e-5 s (E'_cap = 2e7 Pa, docs/MODEL.md
// §2.6), gates 20 mm wide at 20-40 mm and open from t = 0, inlet on. Eight beads are thrown at the gates
// (1.5 m/s, through the middle of the openings), ten more rest on the teeth. Each exit leaves a pending
// bead that the inlet inserts at the top once the insertion sphere is free.
TEST(BeadAccounting, InletBalancesExits) {
  Scene s = paperDefaultScene();
  for (Species& sp : s.species) sp.count = 0;
  s.solver.dt = 1e-5;
  s.solver.stiffnessCap = 2e7;
  for (Gate* g : {&s.container.left, &s.container.right}) {
    g->lower = 0.02;
    g->opening = 0.02;
    g->openTime = 0;
  }
  s.inlet.enabled = true;
  World w(s, InitialFill::Empty);
  const Real z = s.container.gap / 2, len = s.container.length();
  for (int k = 0; k < 4; ++k) {
    w.addBead(k % 2, Vec3(0.03 + 0.015 * k, 0.03, z), Vec3(-1.5, 0.25, 0));
    w.addBead((k + 1) % 2, Vec3(len - 0.03 - 0.015 * k, 0.03, z), Vec3(1.5, 0.25, 0));
  }
  for (int k = 0; k < 10; ++k) w.addBead(k % 2, Vec3(0.12 + 0.02 * k, 0.025, z));
  const BeadCounts& c = w.counts();
  ASSERT_EQ(c.initial, 18);
  const long steps = 8000;  // cheap (18 beads): the same in slow builds
  for (long k = 0; k < steps; ++k) {
    w.step();
    ASSERT_FALSE(w.aborted()) << w.abortReason();
    const int inside = static_cast<int>(w.particles().size());
    ASSERT_EQ(c.initial + c.inserted, exitedTotal(c) + inside) << "step " << k;
    ASSERT_EQ(c.pending, exitedTotal(c) - c.inserted) << "step " << k;
    ASSERT_GE(c.pending, 0);
  }
  EXPECT_GE(exitedTotal(c), 4) << "too few exits for a meaningful test";
  EXPECT_GE(c.inserted, 1) << "the inlet never inserted";
  // Exits are split by side and species; the sample reports the same totals.
  const Sample q = w.sample();
  EXPECT_EQ(q.exitedLeftHeavy + q.exitedLeftLight + q.exitedRightHeavy + q.exitedRightLight, exitedTotal(c));
  EXPECT_EQ(q.inserted, c.inserted);
  EXPECT_EQ(q.nBeads, c.initial + c.inserted - exitedTotal(c));
}

}  // namespace
}  // namespace saw
