// Stability at the extremes (docs/MODEL.md §2.5): each case states what it expects and what would happen without
// the guard it exercises. Scenes are small and short (soft, resolved settings unless the case is about
// stiffness), so the whole file runs in seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/contact_params.h"
#include "sim/stability.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

// 60 beads in a 4-tooth cell, the quickstart's resolved soft setting (dt = 1e-5 s, E'_cap = 2e7 Pa:
// >= 20 steps per collision, docs/MODEL.md §2.6).
Scene smallCell() {
  Scene s = paperDefaultScene();
  s.name = "extreme";
  s.container.teeth = 4;
  s.container.height = 0.10;
  s.species[0].count = 30;
  s.species[1].count = 30;
  s.container.left.enabled = s.container.right.enabled = false;
  s.solver.integrator = Integrator::Verlet;
  s.solver.dt = 1e-5;
  s.solver.stiffnessCap = 2e7;
  s.solver.settleTime = 0.05;
  return s;
}

bool finiteState(const World& w) {
  const Particles& p = w.particles();
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!std::isfinite(p.pos[c][i]) || !std::isfinite(p.vel[c][i])) return false;
  return true;
}

// Runs settle + duration; returns the last sample.
Sample runFor(World& w, Real duration) {
  w.advanceTo(0);
  w.sample();
  w.advanceTo(duration);
  return w.sample();
}

// Real steel modulus against rigid walls at the paper's dt: a steel-wall contact lasts ~1.8 steps
// (docs/MODEL.md §2.4, "steel-rigid wall" row). Expected: refused at load with the pair named. Without the
// check the run would create energy in every steel impact (§2.3) and explode.
TEST(Extremes, RealSteelRigidWallsRefusedAtLoad) {
  Scene s = smallCell();
  s.solver.stiffnessCap = 0;
  s.container.wallYoungs = 0;  // rigid
  const StabilityReport r = assessStability(s, buildContactTable(s));
  ASSERT_TRUE(r.refuse());
  const std::string msg = r.describeWorst(s.solver.dt);
  EXPECT_NE(msg.find("steel"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stiffness_cap"), std::string::npos) << msg;
  EXPECT_LT(r.worst()->stepsPerCollision, 5);
}

// Very soft beads (E' capped at 1e5 Pa): static overlaps of several per cent. Expected: the run
// completes and reports the large overlap in the series (max_overlap_over_d > 2 %), below the abort
// bound of 10 %. Without the report a user would not see that the bed is compressed.
TEST(Extremes, VerySoftBeadsReportLargeOverlaps) {
  Scene s = smallCell();
  s.solver.stiffnessCap = 1e5;
  s.solver.maxOverlapAbort = 0.5;
  World w(s);
  const Sample last = runFor(w, 0.05);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_GT(w.diagnostics().maxOverlapOverD, 0.02);
  EXPECT_GT(last.maxOverlapOverD, 0.0);
  EXPECT_TRUE(finiteState(w));
}

// Gamma >= 10 (30 Hz, 5 mm: Gamma = 18): beads are thrown hard. Expected: no abort, finite state, all
// beads still inside (closed cell). Without the one-sided walls and the escape check a fast bead could
// tunnel through a wall unnoticed.
TEST(Extremes, StrongShakingStaysInside) {
  Scene s = smallCell();
  s.drive = {DriveDirection::Horizontal, 30, 5e-3};
  World w(s);
  runFor(w, 0.1);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_EQ(static_cast<int>(w.particles().size()), 60);
  EXPECT_TRUE(finiteState(w));
}

// Zero gravity with the drive on: nothing settles. Expected: a valid run with finite state; the
// impact-speed estimate stays finite (it uses sqrt(2 g h), here 0).
TEST(Extremes, ZeroGravity) {
  Scene s = smallCell();
  s.model.gravity = 0;
  World w(s);
  runFor(w, 0.05);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_TRUE(std::isfinite(w.stability().impactSpeed));
  EXPECT_TRUE(finiteState(w));
}

// One bead, and no beads: q needs both species, so it is NaN, never 0 or a division by zero.
TEST(Extremes, OneBeadAndNoBeads) {
  for (int n : {0, 1}) {
    Scene s = smallCell();
    s.species[0].count = n;
    s.species[1].count = 0;
    World w(s);
    const Sample last = runFor(w, 0.02);
    EXPECT_FALSE(w.aborted()) << w.abortReason();
    EXPECT_EQ(last.nBeads, n);
    EXPECT_TRUE(std::isnan(last.dxCm));
    if (n == 0) {
      EXPECT_TRUE(std::isnan(last.q));
    }
  }
}

// A densely packed cell (as many beads as the initial lattice holds): expected to settle and shake
// without abort. Without the skin-based neighbour list rebuild a dense bed would miss contacts.
TEST(Extremes, DenselyPackedCell) {
  Scene s = smallCell();
  s.container.height = 0.06;
  s.species[0].count = 60;
  s.species[1].count = 60;
  World w(s);
  runFor(w, 0.03);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_EQ(static_cast<int>(w.particles().size()), 120);
}

// Density ratio 1000:1 (7714 vs 7.714 kg/m^3): the light beads' contacts become 1000^(2/5) = 16x
// shorter at a given stiffness, so the setting that resolves the paper's pair does not resolve this one.
// Expected: refused at load naming the light pair; at the dt the check suggests, a resolved finite run.
// Without the check the light beads would gain energy in every contact (docs/MODEL.md §2.3).
TEST(Extremes, DensityRatioThousand) {
  Scene s = smallCell();
  s.species[1].density = 7.714;
  {
    World w(s);
    ASSERT_TRUE(w.stability().refuse());
    EXPECT_NE(w.stability().describeWorst(s.solver.dt).find("plastic-plastic"), std::string::npos);
    s.solver.dt = w.stability().worst()->dtFor20;
  }
  s.solver.settleTime = 0.02;
  World w(s);
  EXPECT_FALSE(w.stability().warn()) << w.stability().describeWorst(s.solver.dt);
  runFor(w, 0.01);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_TRUE(finiteState(w));
}

// The two ends of the asymmetry range, and friction 0 and 1: all must run (friction 0 selects the
// kernel without tangential forces and rotation).
TEST(Extremes, KappaAndFrictionEnds) {
  for (Real kappa : {0.0, 0.5})
    for (Real mu : {0.0, 1.0}) {
      SCOPED_TRACE("kappa " + std::to_string(kappa) + " mu " + std::to_string(mu));
      Scene s = smallCell();
      s.container.asymmetry = kappa;
      for (Species& sp : s.species) sp.wallStatic = sp.wallDynamic = sp.plateStatic = sp.plateDynamic = mu;
      for (auto& row : s.friction.pairDynamic)
        for (Real& m : row) m = mu;
      if (mu == 0) s.friction.tangentialDamping = 0;
      World w(s);
      EXPECT_EQ(w.kernel().friction, mu > 0);
      runFor(w, 0.03);
      EXPECT_FALSE(w.aborted()) << w.abortReason();
      EXPECT_TRUE(finiteState(w));
    }
}

// Gates open from t = 0 with the inlet off: beads leave and are counted, none vanish.
TEST(Extremes, GatesOpenFromTheStart) {
  Scene s = smallCell();
  s.container.height = 0.06;
  s.species[0].count = 60;
  s.species[1].count = 60;
  s.container.left.enabled = s.container.right.enabled = true;
  s.container.left.openTime = s.container.right.openTime = 0;
  s.container.left.lower = s.container.right.lower = 0.016;
  s.drive = {DriveDirection::Horizontal, 10, 1e-2};
  World w(s);
  runFor(w, test::slowBuild() ? 0.2 : 0.5);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  const BeadCounts& c = w.counts();
  const int exited = c.exited[0][0] + c.exited[0][1] + c.exited[1][0] + c.exited[1][1] + c.exitedOther;
  EXPECT_GT(exited, 0);
  EXPECT_EQ(c.initial, exited + static_cast<int>(w.particles().size()));
}

// An inlet with no room to insert: the inlet point is buried in the bed. Expected (stated behaviour):
// the bead stays pending, each failed attempt is counted, nothing is duplicated or lost.
TEST(Extremes, InletWithoutRoomKeepsBeadsPending) {
  Scene s = smallCell();
  s.container.height = 0.06;
  s.species[0].count = 60;
  s.species[1].count = 60;
  s.container.left.enabled = true;
  s.container.left.openTime = 0;
  s.container.left.lower = 0.016;
  s.inlet.enabled = true;
  s.inlet.y = 0.02;  // inside the bed
  s.inlet.jitter = 0;
  s.drive = {DriveDirection::Horizontal, 10, 1e-2};
  World w(s);
  w.advanceTo(0);
  for (int k = 0; k < (test::slowBuild() ? 5000 : 30000) && !w.aborted(); ++k) {
    w.step();
    const BeadCounts& c = w.counts();
    const int exited = c.exited[0][0] + c.exited[0][1] + c.exited[1][0] + c.exited[1][1] + c.exitedOther;
    ASSERT_EQ(c.initial + c.inserted, exited + static_cast<int>(w.particles().size()));
    ASSERT_EQ(c.pending, exited - c.inserted);
  }
  EXPECT_FALSE(w.aborted()) << w.abortReason();
}

}  // namespace
}  // namespace saw

namespace saw {
namespace {

// A bead rolling out over a gate's lower edge. Two fig. 8 runs aborted with overlaps near 100 % of d:
// the end wall below an opening also acted on a bead whose centre was already outside (pushed out by
// the crowd behind it), shoving it back through the wall. Now a bead exits as soon as its centre crosses
// the wall plane inside the opening, and end walls act only on centres inside the cell. This case (a
// single bead, no crowd) passes with either rule; it pins the exit path: counted once, small overlaps,
// no abort.
TEST(Extremes, BeadLeavesThroughGateEdgeCleanly) {
  Scene s = test::flatFloorScene();
  s.container.left.enabled = true;
  s.container.left.openTime = 0;
  s.solver.dt = 1e-6;
  World w(s, InitialFill::Empty);
  const Real r = s.species[0].diameter / 2;
  // Resting on the gate's lower edge, just inside, rolling slowly out: it tips over the edge and falls.
  const Real y = s.container.left.lower + std::sqrt(1 - 0.05 * 0.05) * r;
  w.addBead(test::kSteel, Vec3(0.05 * r, y, s.container.gap / 2), Vec3(-0.1, 0, 0));
  for (int k = 0; k < 200000 && w.particles().size() == 1 && !w.aborted(); ++k) w.step();
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_EQ(w.particles().size(), 0u);
  EXPECT_EQ(w.counts().exited[0][0], 1);
  EXPECT_LT(w.diagnostics().maxOverlapOverD, 0.02);
}

// A bead whose velocity is not finite stops the run at the step it appears, wherever it stands in its
// chunk of beads: the monitors keep a non-finite speed against every finite one after it. (A running
// maximum that let a later finite speed replace the NaN would miss it, and the NaN would spread through
// the contacts into positions the neighbour list then bins.)
TEST(Extremes, ANonFiniteVelocityAbortsWhereverTheBeadStands) {
  for (const Real bad : {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity()})
    for (int at = 0; at < 3; ++at) {
      Scene s = test::flatFloorScene();
      World w(s, InitialFill::Empty);
      const Real d = s.species[0].diameter;
      for (int k = 0; k < 3; ++k) {
        const Vec3 v = k == at ? Vec3(bad, 0, 0) : Vec3(0.01, 0, 0);
        w.addBead(test::kSteel, Vec3((2 + 3 * k) * d, 3 * d, s.container.gap / 2), v);
      }
      w.step();
      ASSERT_TRUE(w.aborted()) << "bead " << at << " of 3 with v_x = " << bad;
      EXPECT_NE(w.abortReason().find("NaN or infinite"), std::string::npos) << w.abortReason();
    }
}

}  // namespace
}  // namespace saw
