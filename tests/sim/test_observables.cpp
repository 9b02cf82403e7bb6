// T11 (docs/MODEL.md §3, §1.9): the separation factor q (eq. 4) and Delta x_cm (eq. 5), as pure functions
// and through World::sample on hand-placed beads, and the container-frame halves while displaced.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/drive.h"
#include "sim/observables.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kPlastic;
using test::kSteel;

// The hand-checkable values of docs/MODEL.md §1.9 (exact integer arithmetic: 1e-12).
TEST(T11Diagnostics, SeparationFactorExamples) {
  // HalfCounts{leftHeavy, leftLight, rightHeavy, rightLight}
  EXPECT_NEAR(separationFactor({5, 45, 40, 10}), 70, 1e-12);
  EXPECT_NEAR(separationFactor({0, 50, 50, 0}), 100, 1e-12);
  EXPECT_NEAR(separationFactor({25, 25, 25, 25}), 0, 1e-12);
  EXPECT_TRUE(std::isnan(separationFactor({0, 0, 0, 0}))) << "an empty cell has no q: NaN, not 0";
}

// Heavy and light are the densest and the least dense species; where either is shared (or there is one
// species) they are undefined, never an arbitrary choice by index.
TEST(T11Diagnostics, HeavyAndLightAreDefinedOnlyByDistinctDensities) {
  const auto hl = [](std::vector<Real> d) { return heavyAndLightSpecies(d); };
  EXPECT_EQ(hl({7714, 822}).heavy, 0);
  EXPECT_EQ(hl({7714, 822}).light, 1);
  EXPECT_EQ(hl({822, 2500, 7714}).heavy, 2);
  EXPECT_EQ(hl({822, 2500, 7714}).light, 0);
  for (const std::vector<Real>& d : {std::vector<Real>{7714}, {2500, 2500}, {7714, 7714, 822}, {7714, 822, 822}}) {
    SCOPED_TRACE(d.size());
    EXPECT_EQ(hl(d).heavy, -1);
    EXPECT_EQ(hl(d).light, -1);
    EXPECT_FALSE(hl(d).defined());
  }
}

TEST(T11Diagnostics, HalvesAndCentreOfMass) {
  const std::vector<Real> x = {0.1, 0.2, 0.3, 0.35, 0.05};
  const std::vector<int> sp = {0, 0, 1, 1, 2};  // species 2 is neither heavy nor light: ignored
  const HalfCounts c = countHalves(x, sp, 0, 1, 0.215);
  EXPECT_EQ(c.leftHeavy, 2);
  EXPECT_EQ(c.leftLight, 0);
  EXPECT_EQ(c.rightHeavy, 0);
  EXPECT_EQ(c.rightLight, 2);
  // x_cm,l - x_cm,h = 0.325 - 0.15 = 0.175 m.
  EXPECT_NEAR(centreOfMassDifference(x, sp, 0, 1), 0.175, 1e-15);
  EXPECT_TRUE(std::isnan(centreOfMassDifference(x, sp, 0, 3)));
}

// World::sample over 100 hand-placed beads: right (N_h, N_l) = (40, 10), left (5, 45) -> q = 70 %, and
// Delta x_cm equal to the mean-x difference of the placed beads (1e-12 m: sums of 50 numbers).
TEST(T11Diagnostics, SampleOnHandPlacedBeads) {
  Scene s = test::flatFloorScene();
  s.model.damping = DampingMode::PaperLiteral;  // no contacts: skip the damping calibration at load
  s.model.gravity = 0;
  World w(s, InitialFill::Empty);
  ASSERT_EQ(w.heavySpecies(), kSteel);
  ASSERT_EQ(w.lightSpecies(), kPlastic);
  Real sumH = 0, sumL = 0;
  int nH = 0, nL = 0;
  auto place = [&](Real xStart, int heavy) {
    for (int k = 0; k < 50; ++k) {
      const int sp = k < heavy ? kSteel : kPlastic;
      const Real x = xStart + (k % 25) * 0.008, y = 0.05 + (k / 25) * 0.01;
      w.addBead(sp, Vec3(x, y, s.container.gap / 2));
      (sp == kSteel ? sumH : sumL) += x;
      ++(sp == kSteel ? nH : nL);
    }
  };
  place(0.01, 5);    // left half [0, 0.215): 5 heavy, 45 light
  place(0.225, 40);  // right half: 40 heavy, 10 light
  const Sample q = w.sample();
  EXPECT_EQ(q.nLeftHeavy, 5);
  EXPECT_EQ(q.nLeftLight, 45);
  EXPECT_EQ(q.nRightHeavy, 40);
  EXPECT_EQ(q.nRightLight, 10);
  EXPECT_NEAR(q.q, 70, 1e-12);
  EXPECT_NEAR(q.dxCm, sumL / nL - sumH / nH, 1e-12);
  EXPECT_EQ(q.nBeads, 100);
  EXPECT_TRUE(std::isnan(q.qExit)) << "no bead has left yet";
}

// Halves are the container's, split at its own midline, while it is displaced by +-x0 (15 Hz, 5 mm).
// Two free beads (gravity off) stay at rest in the lab while the container moves: the heavy one starts
// 1.5 x0 right of the midline, the light one 0.5 x0 right. At t = T/2 (X = +x0, container-frame shift
// -2 x0) both are in the container's left half although the heavy one is right of the undisplaced
// (lab) midline; at t = T (X = -x0) both are back right although the light one is left of the lab
// midline. Margins are 0.5 x0 = 2.5 mm, far above the integration error of a free bead (T8).
TEST(T11Diagnostics, ContainerFrameHalvesWhileDisplaced) {
  Scene s = test::flatFloorScene();
  s.model.damping = DampingMode::PaperLiteral;  // no contacts: skip the damping calibration at load
  s.model.gravity = 0;
  s.drive.frequency = 15;
  s.drive.amplitude = 5e-3;
  const Real x0 = s.drive.amplitude, T = 1 / s.drive.frequency;
  s.solver.dt = T / 6000;  // T/2 and T are whole steps
  World w(s, InitialFill::Empty);
  const Real mid = s.container.length() / 2, z = s.container.gap / 2;
  w.addBead(kSteel, Vec3(mid + 1.5 * x0, 0.1, z));
  w.addBead(kPlastic, Vec3(mid + 0.5 * x0, 0.12, z));  // 2 cm higher: the two never touch
  const auto& p = w.particles();
  w.advanceTo(T / 2);
  ASSERT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_NEAR(w.time(), T / 2, 1e-12);
  Sample a = w.sample();
  EXPECT_NEAR(a.containerX, x0, 1e-9);
  EXPECT_EQ(a.nLeftHeavy, 1);
  EXPECT_EQ(a.nLeftLight, 1);
  EXPECT_NEAR(a.q, 0, 1e-12);
  // The lab-frame split at the undisplaced midline would disagree (the test discriminates).
  EXPECT_GT(p.pos[0][0] + a.containerX, mid);
  w.advanceTo(T);
  Sample b = w.sample();
  EXPECT_NEAR(b.containerX, -x0, 1e-9);
  EXPECT_EQ(b.nRightHeavy, 1);
  EXPECT_EQ(b.nRightLight, 1);
  EXPECT_LT(p.pos[0][1] + b.containerX, mid);
  // Delta x_cm does not depend on the frame (eq. 5): -x0 in both samples (up to integration error).
  EXPECT_NEAR(a.dxCm, -x0, 1e-6);
  EXPECT_NEAR(b.dxCm, -x0, 1e-6);
}

}  // namespace
}  // namespace saw
