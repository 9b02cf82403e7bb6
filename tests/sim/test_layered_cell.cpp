// A layered (3D) cell, G = 5 d: the beads fill every layer across the gap, settle inside the box (the
// plates hold them with the wall law), form a bed about G / (1.1 d) times shallower than the same beads
// in a monolayer, and conserve energy as the monolayer does; the neighbour grid is 3D; the inlet spans
// the width. A monolayer keeps one grid cell across its gap and its inlet's mid-plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "sim/boundaries.h"
#include "sim/container_geometry.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

constexpr Real kD = 6e-3;

// The paper's cell and species, 4 teeth, the fast setting (dt 1e-5 s, E' capped at 2e7 Pa), no drive:
// the beads fall from the lattice and settle.
Scene settlingScene(Real gap, int perSpecies) {
  Scene s = paperDefaultScene();
  s.container.teeth = 4;
  s.container.height = 0.12;
  s.container.gap = gap;
  s.container.left.enabled = s.container.right.enabled = false;
  for (Species& sp : s.species) sp.count = perSpecies;
  s.drive.amplitude = 0;
  s.solver.integrator = Integrator::Verlet;
  s.solver.dt = 1e-5;
  s.solver.stiffnessCap = 2e7;
  s.solver.settleTime = test::slowBuild() ? 0.15 : 0.5;
  return s;
}

Real meanY(const Particles& p) {
  Real y = 0;
  for (std::size_t i = 0; i < p.size(); ++i) y += p.pos[1][i];
  return y / static_cast<Real>(p.size());
}

TEST(LayeredCell, FillsEveryLayerAndSettlesInsideTheBox) {
  const Real gap = 5 * kD;
  const Scene s = settlingScene(gap, 150);
  ASSERT_TRUE(layeredCell(s));
  World w(s);
  // 30 mm / (1.2 d = 7.2 mm cutoff): 4 cells deep.
  EXPECT_EQ(w.neighbourGridDepth(), 4);
  // The lattice stacks floor(G / 1.1 d) = 4 layers across the gap (z jitter 0.03 d around each).
  std::set<long> layers;
  for (std::size_t i = 0; i < w.particles().size(); ++i) layers.insert(std::lround(w.particles().pos[2][i] / (0.5 * kD)));
  EXPECT_EQ(layers.size(), 4u);
  const Real e0 = w.containerFrameEnergy();
  w.advanceTo(0);
  ASSERT_FALSE(w.aborted()) << w.abortReason();
  const Particles& p = w.particles();
  ASSERT_EQ(p.size(), 300u);
  // Inside the box: no bead deeper into a plate than the largest overlap the fast setting gives at
  // the fall's impact speed (dmax/d ~ 5 % at 1.7 m/s, `sawtooth check`); at rest it is far smaller.
  int front = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Real r = p.radius[i], z = p.pos[2][i];
    EXPECT_GT(z, r - 0.05 * kD) << "bead " << i;
    EXPECT_LT(z, gap - r + 0.05 * kD) << "bead " << i;
    front += z > gap / 2;
  }
  // The beads use the depth: neither half of the gap holds fewer than a third of them.
  EXPECT_GT(front, 100);
  EXPECT_LT(front, 200);
  // Energy: the ledger balances (E - E0 - W + D within 2 % of the dissipated energy, as for the
  // monolayer's settling; the work is zero without a drive), and the fall lost energy.
  const Sample q = w.sample();
  EXPECT_LT(std::abs(q.energyResidual), 0.02);
  EXPECT_LT(w.containerFrameEnergy(), e0);
}

// The same 300 beads in a monolayer (G = 1.1 d) and across G = 5 d: the layered bed's centre of mass is
// much lower. Estimate: bed depth scales as 1 / (layers), 1 layer against about 4, so the mean height
// above the base is under half the monolayer's (the tooth height adds the same to both).
TEST(LayeredCell, ALayeredBedIsShallowerThanAMonolayer) {
  World mono(settlingScene(1.1 * kD, 150)), layered(settlingScene(5 * kD, 150));
  EXPECT_EQ(mono.neighbourGridDepth(), 1);
  mono.advanceTo(0);
  layered.advanceTo(0);
  ASSERT_FALSE(mono.aborted() || layered.aborted());
  const Real hMono = meanY(mono.particles()), hLayered = meanY(layered.particles());
  EXPECT_LT(hLayered, 0.5 * hMono) << "layered " << hLayered << " m, monolayer " << hMono << " m";
}

// The inlet of a layered cell draws z uniformly over [r, G - r]; a monolayer's stays at G / 2.
TEST(LayeredCell, TheInletSpansTheWidth) {
  for (const Real gap : {1.1 * kD, 5 * kD}) {
    SCOPED_TRACE(gap);
    Scene s = settlingScene(gap, 10);
    s.inlet.enabled = true;
    Boundaries b;
    b.configure(s);
    const ContainerOutline o = buildOutline(s, 0);
    std::mt19937_64 rng(3);
    Real lo = 1, hi = -1, sum = 0, sum2 = 0;
    const int n = 400;
    for (int k = 0; k < n; ++k) {
      const Real z = b.nextInsertion(s, o, rng).position.z();
      lo = std::min(lo, z), hi = std::max(hi, z), sum += z, sum2 += z * z;
    }
    if (gap < 2 * kD) {
      EXPECT_EQ(lo, gap / 2);
      EXPECT_EQ(hi, gap / 2);
      continue;
    }
    const Real r = kD / 2, width = gap - 2 * r;
    EXPECT_GE(lo, r);
    EXPECT_LE(hi, gap - r);
    // Uniform over the width: mean mid-gap, SD width / sqrt(12); 400 draws put both within a few %.
    const Real mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, gap / 2, 0.05 * width);
    EXPECT_NEAR(sd, width / std::sqrt(12.0), 0.1 * width / std::sqrt(12.0));
  }
}

}  // namespace
}  // namespace saw
