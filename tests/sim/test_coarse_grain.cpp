// The coarse-grained fields (sim/coarse_grain.h) against conservation and closed forms: the field holds
// the beads' mass (also next to a wall), a hexagonal packing has its analytic packing fraction inside
// the bed, a rigid translation gives a uniform velocity and zero temperature, a bed at rest zero
// temperature, and a two-valued velocity distribution its variance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "sim/coarse_grain.h"

namespace saw {
namespace {

constexpr Real kD = 0.006, kGap = 0.0075;

struct Beads {
  std::vector<Real> x, y, z, vx, vy, vz, radius, mass;
  std::vector<int> species;
  void add(int sp, Real px, Real py, Vec3 v = Vec3::Zero()) {
    x.push_back(px), y.push_back(py), z.push_back(kGap / 2);
    vx.push_back(v.x()), vy.push_back(v.y()), vz.push_back(v.z());
    radius.push_back(kD / 2);
    mass.push_back(sp == 0 ? 8.72e-4 : 9.3e-5);  // the paper's steel and plastic beads (Table 1)
    species.push_back(sp);
  }
  FrameView view() const {
    FrameView f;
    f.x = x, f.y = y, f.z = z, f.vx = vx, f.vy = vy, f.vz = vz, f.radius = radius, f.mass = mass;
    f.species = species;
    f.heavySpecies = 0, f.lightSpecies = 1;
    return f;
  }
  Real totalMass(int sp = -1) const {
    Real m = 0;
    for (std::size_t i = 0; i < mass.size(); ++i)
      if (sp < 0 || species[i] == sp) m += mass[i];
    return m;
  }
};

FieldSums sumsOf(const Beads& b, Real length, Real height, Real cell, Real width) {
  FieldSums s;
  s.reset(gridOver(length, height, cell), kGap, false);
  coarseGrain(b.view(), width, s);
  return s;
}

// Mass: each bead's weights are normalised over the nodes they reach, so the grid integral of the
// density is the beads' mass to rounding (1e-12 relative), for beads anywhere in the cell, touching
// a wall or in a corner, per species too.
TEST(CoarseGrain, FieldHoldsTheBeadMass) {
  Beads b;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<Real> ux(0.003, 0.427), uy(0.003, 0.147);
  for (int k = 0; k < 400; ++k) b.add(k % 3 == 0 ? 0 : 1, ux(rng), uy(rng));
  b.add(0, 0.003, 0.003);    // a corner
  b.add(1, 0.427, 0.1);      // the right wall
  for (Real cell : {kD, 0.5 * kD}) {
    const FieldSums s = sumsOf(b, 0.43, 0.15, cell, 0.5 * kD);
    EXPECT_NEAR(integratedMass(s) / b.totalMass(), 1, 1e-12) << "cell " << cell;
    EXPECT_NEAR(integratedMass(s, kHeavyBeads) / b.totalMass(0), 1, 1e-12);
    EXPECT_NEAR(integratedMass(s, kLightBeads) / b.totalMass(1), 1, 1e-12);
  }
}

// A hexagonal packing of spheres (diameter d, one layer in a gap G) has the packing fraction
// (pi d^3 / 6) / ((sqrt 3 / 2) d^2 G) = 0.6046 for G = 1.25 d. Inside the bed (nodes more than 4 d
// from its edges, where the kernel, cut at 3 w = 1.5 d, sees only lattice) the field is the lattice's
// mean plus its Fourier harmonics filtered by the kernel: the Gaussian of sd w = d/2 damps the first
// shell (|k| = 4 pi / (sqrt 3 d), six vectors of amplitude 1) to exp(-k^2 w^2 / 2) = 1.4e-3 each, so a
// node may differ by up to 6 x 1.4e-3 = 0.8 % (plus a little from the cut at 3 w, which normalisation
// keeps out of the mean): 1.5 % per node. Averaged over the nodes inside, the harmonics cancel: 0.1 %.
// At grid spacing w the sampling error of each bead's normalisation is ~exp(-2 pi^2) = 3e-9.
TEST(CoarseGrain, HexagonalPackingHasItsAnalyticPackingFraction) {
  Beads b;
  const Real rowPitch = std::sqrt(3.0) / 2 * kD;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 60; ++i) b.add(0, kD / 2 + i * kD + (j % 2) * kD / 2, kD / 2 + j * rowPitch);
  const Real top = kD / 2 + 23 * rowPitch, right = kD / 2 + 59.5 * kD;
  const FieldSums s = sumsOf(b, 0.43, 0.15, 0.5 * kD, 0.5 * kD);
  const Fields f = deriveFields(s);
  const Real analytic = (std::numbers::pi * kD * kD * kD / 6) / (std::sqrt(3.0) / 2 * kD * kD * kGap);
  int inside = 0;
  Real sum = 0;
  for (int j = 0; j < f.grid.ny; ++j)
    for (int i = 0; i < f.grid.nx; ++i) {
      const Real x = f.grid.x(i), y = f.grid.y(j);
      if (x < 4 * kD || x > right - 4 * kD || y < 4 * kD || y > top - 4 * kD) continue;
      ++inside;
      const std::size_t k = static_cast<std::size_t>(j) * f.grid.nx + i;
      sum += f.packingFraction[kAllBeads][k];
      ASSERT_NEAR(f.packingFraction[kAllBeads][k] / analytic, 1, 0.015) << "node (" << x << ", " << y << ")";
      EXPECT_EQ(f.packingFraction[kLightBeads][k], 0);
    }
  ASSERT_GT(inside, 500);
  EXPECT_NEAR(sum / inside / analytic, 1, 1e-3);
}

// A rigid translation: the velocity field equals it wherever there is mass (1e-12 relative: a ratio of
// sums of the same terms) and the temperature and kinetic stress vanish (to rounding of v - V: below
// 1e-24 m^2/s^2, 1e-18 Pa). A bed at rest has exactly zero temperature and stress.
TEST(CoarseGrain, RigidTranslationIsUniformAndCold) {
  Beads b;
  const Vec3 v(0.25, -0.07, 0);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 40; ++i) b.add((i + j) % 2, 0.01 + i * kD, 0.01 + j * kD, v);
  const Fields f = deriveFields(sumsOf(b, 0.43, 0.15, kD, 0.5 * kD));
  int withMass = 0;
  for (std::size_t k = 0; k < f.grid.nodes(); ++k) {
    if (!(f.density[k] > 0)) {
      EXPECT_TRUE(std::isnan(f.vx[kAllBeads][k])) << "no mass, no velocity";
      continue;
    }
    ++withMass;
    EXPECT_NEAR(f.vx[kAllBeads][k], 0.25, 1e-12);
    EXPECT_NEAR(f.vy[kAllBeads][k], -0.07, 1e-12);
    if (f.packingFraction[kLightBeads][k] > 0) {
      EXPECT_NEAR(f.vx[kLightBeads][k], 0.25, 1e-12);
    }
    EXPECT_LT(f.temperature[k], 1e-24);
    EXPECT_LT(std::abs(f.stressXx[k]) + std::abs(f.stressXy[k]) + std::abs(f.stressYy[k]), 1e-18);
  }
  EXPECT_GT(withMass, 300);
  Beads rest = b;
  for (std::size_t i = 0; i < rest.x.size(); ++i) rest.vx[i] = rest.vy[i] = 0;
  const Fields r = deriveFields(sumsOf(rest, 0.43, 0.15, kD, 0.5 * kD));
  for (std::size_t k = 0; k < r.grid.nodes(); ++k)
    if (r.density[k] > 0) {
      EXPECT_EQ(r.temperature[k], 0);
      EXPECT_EQ(r.stressXx[k], 0);
    }
}

// Pairs of equal beads at the same place moving at +-u along x (so the local mean velocity is 0 at
// every node): T = u^2 / 3 in the slab and the kinetic stress xx = rho u^2 (1e-12 relative).
TEST(CoarseGrain, TwoValuedVelocitiesGiveTheirVariance) {
  Beads b;
  const Real u = 0.1;
  for (int i = 0; i < 30; ++i) {
    b.add(0, 0.02 + i * kD, 0.05, Vec3(u, 0, 0));
    b.add(0, 0.02 + i * kD, 0.05, Vec3(-u, 0, 0));
  }
  const Fields f = deriveFields(sumsOf(b, 0.43, 0.15, kD, 0.5 * kD));
  for (std::size_t k = 0; k < f.grid.nodes(); ++k) {
    if (!(f.density[k] > 1e-9)) continue;
    EXPECT_NEAR(f.vx[kAllBeads][k], 0, 1e-15);
    EXPECT_NEAR(f.temperature[k], u * u / 3, 1e-12 * u * u);
    EXPECT_NEAR(f.stressXx[k], f.density[k] * u * u, 1e-12 * f.density[k] * u * u);
  }
}

// Summed frames average: two frames of the same beads give the fields of one (the frame count divides).
TEST(CoarseGrain, SumsOfFramesAverage) {
  Beads b;
  for (int i = 0; i < 30; ++i) b.add(i % 2, 0.02 + i * kD, 0.05, Vec3(0.01 * i, 0, 0));
  const FieldSums one = sumsOf(b, 0.43, 0.15, kD, 0.5 * kD);
  FieldSums two = one;
  two.add(one);
  EXPECT_EQ(two.frames, 2);
  const Fields a = deriveFields(one), c = deriveFields(two);
  for (std::size_t k = 0; k < a.grid.nodes(); ++k) {
    EXPECT_NEAR(c.density[k], a.density[k], 1e-12 * (1 + a.density[k]));
    if (a.density[k] > 0) {
      EXPECT_NEAR(c.vx[kAllBeads][k], a.vx[kAllBeads][k], 1e-12);
    }
  }
  EXPECT_NEAR(integratedMass(two), b.totalMass(), 1e-12 * b.totalMass());
}

}  // namespace
}  // namespace saw
