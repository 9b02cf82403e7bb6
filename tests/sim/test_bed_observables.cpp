// The bed-state columns of series.csv (sim/bed_observables.h, docs/OBSERVABLES.md) on hand-made states
// with closed-form values: Delta y_cm and q_signed, Lacey's M for a fully segregated and a random
// arrangement, the granular temperature of a rigid translation, of a bed at rest and of a two-valued
// velocity distribution, and the packing fraction of a hexagonal bed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "sim/bed_observables.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

using test::kPlastic;
using test::kSteel;

// Beads as plain arrays, viewed through a FrameView as World::frame would.
struct Beads {
  std::vector<Real> x, y, z, vx, vy, vz, wx, wy, wz, radius, mass;
  std::vector<int> species;
  void add(int sp, Real px, Real py, Real r = 0.003, Vec3 v = Vec3::Zero(), Vec3 w = Vec3::Zero()) {
    x.push_back(px), y.push_back(py), z.push_back(0.0035);
    vx.push_back(v.x()), vy.push_back(v.y()), vz.push_back(v.z());
    wx.push_back(w.x()), wy.push_back(w.y()), wz.push_back(w.z());
    radius.push_back(r), mass.push_back(1e-3), species.push_back(sp);
  }
  FrameView view(const ContainerOutline* outline = nullptr, bool planar = false) const {
    FrameView f;
    f.outline = outline;
    f.x = x, f.y = y, f.z = z, f.vx = vx, f.vy = vy, f.vz = vz, f.wx = wx, f.wy = wy, f.wz = wz;
    f.radius = radius, f.mass = mass, f.species = species;
    f.heavySpecies = 0, f.lightSpecies = 1, f.planar = planar;
    return f;
  }
};

// q_signed keeps eq. (4)'s magnitude when the halves have excesses of opposite species and tells the
// side of the light beads by its sign (exact integer arithmetic: 1e-12).
TEST(BedObservables, SignedSeparationFactor) {
  // HalfCounts{leftHeavy, leftLight, rightHeavy, rightLight}
  EXPECT_NEAR(signedSeparationFactor({0, 50, 50, 0}), -100, 1e-12) << "all light beads on the left";
  EXPECT_NEAR(signedSeparationFactor({50, 0, 0, 50}), 100, 1e-12) << "all light beads on the right";
  EXPECT_NEAR(signedSeparationFactor({25, 25, 25, 25}), 0, 1e-12);
  // Right (40 h, 10 l), left (5 h, 45 l): q = 70 %, the light excess is on the left.
  EXPECT_NEAR(signedSeparationFactor({5, 45, 40, 10}), -70, 1e-12);
  // Both halves with a light excess: |q_signed| < q (q = (10 + 10) / 100 = 20 %).
  EXPECT_NEAR(signedSeparationFactor({20, 30, 20, 30}), 0, 1e-12);
  EXPECT_TRUE(std::isnan(signedSeparationFactor({0, 0, 0, 0})));
}

// Through World::sample: heavy beads in a row at y = 1 cm on the left, light ones at y = 5 cm on the
// right give Delta y_cm = +4 cm and q_signed = +100 %; the series' new columns come with every sample.
TEST(BedObservables, SampleOfALayeredBed) {
  Scene s = test::flatFloorScene();
  s.model.damping = DampingMode::PaperLiteral;  // no contacts: skip the damping calibration at load
  s.model.gravity = 0;
  World w(s, InitialFill::Empty);
  const Real z = s.container.gap / 2;
  for (int k = 0; k < 20; ++k) {
    w.addBead(kSteel, Vec3(0.01 + 0.008 * k, 0.01, z));
    w.addBead(kPlastic, Vec3(0.25 + 0.008 * k, 0.05, z));
  }
  const Sample a = w.sample();
  EXPECT_NEAR(a.dyCm, 0.04, 1e-12);
  EXPECT_NEAR(a.qSigned, 100, 1e-12);
  EXPECT_NEAR(a.q, 100, 1e-12);
  EXPECT_NEAR(a.yCmHeavy, 0.01, 1e-12);
  EXPECT_NEAR(a.yCmLight, 0.05, 1e-12);
  EXPECT_EQ(a.temperatureHeavy, 0) << "beads at rest have no temperature";
  EXPECT_EQ(a.vxLight, 0);
  EXPECT_TRUE(std::isnan(a.exitRateLeftHeavy)) << "no drive time yet: no rate";
}

// Fully segregated: light beads fill the cells of the left half, heavy beads those of the right; every
// cell is pure, sigma^2 = sigma_0^2 and M = 0 (exact up to rounding: 1e-12).
TEST(BedObservables, LaceyIsZeroWhenSegregated) {
  Beads b;
  const Real cell = 0.024, pitch = 0.006;  // 4 x 4 beads per cell
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j) b.add(i < 20 ? 1 : 0, (i + 0.5) * pitch, (j + 0.5) * pitch);
  const LaceyIndex m = laceyMixingIndex(b.x, b.y, b.species, 0, 1, cell);
  EXPECT_NEAR(m.m, 0, 1e-12);
  EXPECT_NEAR(m.beadsPerCell, 16, 1e-12);
}

// A random arrangement: 200 x 200 lattice sites, labels a random permutation of 20000 light and 20000
// heavy. Then E[sigma^2] = sigma_R^2 (N - n)/(N - 1) and M = 1 + O(n/N); the spread of sigma^2 over
// 2500 cells of 16 beads is sqrt(2/2500) = 2.8 % of sigma_R^2, i.e. 0.0019 in M: 0.01 is 5 SD.
// A layered arrangement (light on top) gives M near 0, so the check discriminates.
TEST(BedObservables, LaceyIsOneForARandomMixture) {
  Beads b;
  std::vector<int> labels(40000);
  for (std::size_t k = 0; k < labels.size(); ++k) labels[k] = k < 20000 ? 1 : 0;
  std::mt19937_64 rng(2024);
  std::shuffle(labels.begin(), labels.end(), rng);
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) b.add(labels[static_cast<std::size_t>(i * 200 + j)], (i + 0.5) * 0.006, (j + 0.5) * 0.006);
  const LaceyIndex m = laceyMixingIndex(b.x, b.y, b.species, 0, 1, 0.024);
  EXPECT_NEAR(m.m, 1, 0.01);
  for (std::size_t k = 0; k < b.y.size(); ++k) b.species[k] = b.y[k] > 0.6 ? 1 : 0;
  EXPECT_LT(laceyMixingIndex(b.x, b.y, b.species, 0, 1, 0.024).m, 0.05);
  EXPECT_TRUE(std::isnan(laceyMixingIndex(b.x, b.y, b.species, 0, -1, 0.024).m)) << "one species: no index";
}

// A rigid translation has a mean velocity equal to it and zero temperature (to rounding: the mean of
// equal numbers differs from them by at most a few ulps, so T < 1e-28 m^2/s^2 for |v| ~ 0.3 m/s).
TEST(BedObservables, RigidTranslationHasNoTemperature) {
  Beads b;
  const Vec3 v(0.31, -0.12, 0.0);
  for (int k = 0; k < 100; ++k) b.add(k % 2, 0.01 + 0.007 * k, 0.02 + 0.001 * (k % 7), 0.003, v);
  const FrameView f = b.view();
  for (int sp : {0, 1}) {
    const SpeciesMotion m = speciesMotion(f, sp);
    EXPECT_NEAR(m.vx, 0.31, 1e-15);
    EXPECT_NEAR(m.vy, -0.12, 1e-15);
    EXPECT_LT(m.temperature, 1e-28);
    EXPECT_EQ(m.rotationalTemperature, 0);
  }
}

// Velocities +-u along x about a drift V and spins +-w about z: T = u^2 / 3 and T_rot = (2/5) r^2 w^2 / 3
// in the slab; u^2 / 2 and (2/5) r^2 w^2 in the planar model (exact sums of equal terms: 1e-12 relative).
TEST(BedObservables, TwoValuedVelocitiesGiveTheirVariance) {
  Beads b;
  const Real u = 0.2, w = 30, r = 0.003, drift = 0.05;
  for (int k = 0; k < 10; ++k) {
    const Real sgn = k % 2 ? 1 : -1;
    b.add(0, 0.01 * (k + 1), 0.02, r, Vec3(drift + sgn * u, 0, 0), Vec3(0, 0, sgn * w));
  }
  const SpeciesMotion slab = speciesMotion(b.view(), 0);
  EXPECT_NEAR(slab.vx, drift, 1e-15);
  EXPECT_NEAR(slab.temperature, u * u / 3, 1e-12 * u * u);
  EXPECT_NEAR(slab.rotationalTemperature, 0.4 * r * r * w * w / 3, 1e-12 * r * r * w * w);
  const SpeciesMotion planar = speciesMotion(b.view(nullptr, true), 0);
  EXPECT_NEAR(planar.temperature, u * u / 2, 1e-12 * u * u);
  EXPECT_NEAR(planar.rotationalTemperature, 0.4 * r * r * w * w, 1e-12 * r * r * w * w);
  EXPECT_TRUE(std::isnan(speciesMotion(b.view(), 1).temperature)) << "no beads of species 1";
}

// A hexagonal bed of R rows on a flat floor (y = 0) filling the cell's length L: its top is at
// d + (R - 1) (sqrt 3 / 2) d, the bed volume G L top and the packing fraction N (pi d^3 / 6) / (G L top),
// which tends to the hexagonal slab value (pi d^3 / 6) / ((sqrt 3 / 2) d^2 G) for many rows. Exact
// geometry: 1e-12 relative (the column floors are exact on a flat base).
TEST(BedObservables, HexagonalBedPackingFraction) {
  const Real d = 0.006, r = d / 2, gap = 0.0075;
  const int perRow = 40, rows = 10;
  ContainerOutline o;
  o.length = perRow * d;
  o.gap = gap;
  o.base = {Vec2(0, 0), Vec2(o.length, 0)};
  Beads b;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < perRow - (j % 2); ++i) b.add(j < 5 ? 0 : 1, r + i * d + (j % 2) * r, r + j * std::sqrt(3.0) / 2 * d, r);
  const BedProfile bed = bedProfile(b.view(&o), 2 * d);
  const Real top = d + (rows - 1) * std::sqrt(3.0) / 2 * d;
  const Real beadVolume = std::numbers::pi * d * d * d / 6;
  const Real n = static_cast<Real>(b.x.size());
  EXPECT_NEAR(bed.height, top, 1e-12 * top);
  EXPECT_NEAR(bed.packingFraction, n * beadVolume / (gap * o.length * top), 1e-12);
  EXPECT_NEAR(bed.packingFractionHeavy + bed.packingFractionLight, bed.packingFraction, 1e-12);
  // Against the bulk hexagonal value: the bottom and top half-rows leave (1 - sqrt 3 / 2) d of space,
  // so with 10 rows the bed is 10 x 0.866 / (1 + 9 x 0.866) = 0.985 of the bulk value, and the odd
  // rows are one bead short (395 / 400): 0.972 in all, inside 3 %.
  const Real bulk = beadVolume / (std::sqrt(3.0) / 2 * d * d * gap);
  EXPECT_NEAR(bed.packingFraction / bulk, 1, 0.03);
}

// Heavy and light undefined (one species, or two of equal density: World's heavy and light are -1):
// the per-species packing fractions are NaN, not 0, while the bed's own stays defined.
TEST(BedObservables, UndefinedHeavyAndLightGiveNaNPerSpeciesPacking) {
  const Real d = 0.006, r = d / 2;
  ContainerOutline o;
  o.length = 10 * d;
  o.gap = 0.0075;
  o.base = {Vec2(0, 0), Vec2(o.length, 0)};
  Beads b;
  for (int i = 0; i < 10; ++i) b.add(0, r + i * d, r, r);
  FrameView f = b.view(&o);
  f.heavySpecies = -1, f.lightSpecies = -1;
  const BedProfile bed = bedProfile(f, 2 * d);
  EXPECT_GT(bed.packingFraction, 0);
  EXPECT_TRUE(std::isnan(bed.packingFractionHeavy));
  EXPECT_TRUE(std::isnan(bed.packingFractionLight));
}

}  // namespace
}  // namespace saw
