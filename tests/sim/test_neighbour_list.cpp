// The half Verlet list of sim/neighbour_list.h against brute force, in random configurations (fixed
// seeds): after a build its slots are exactly the pairs closer than the cutoff (largest diameter +
// skin), each once with j > i, with consistent owners and partner lists; while no bead has moved more
// than skin/2 every pair that can touch is still a slot; the same holds after rebuilds, after bead
// removal and after a spatial re-sort; movedTooFar trips exactly when a bead passes skin/2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "sim/neighbour_list.h"
#include "sim/particles.h"

namespace saw {
namespace {

using Pairs = std::set<std::pair<int, int>>;

constexpr Real kMaxDiameter = 6e-3;           // the larger of the two bead sizes [m]
constexpr Real kSkin = 0.2 * kMaxDiameter;    // World's skin
constexpr Real kCutoff = kMaxDiameter + kSkin;
constexpr Real kXMin = 0, kXMax = 0.12, kYMin = 0, kYMax = 0.08, kGap = 6.6e-3;

// n beads of diameter 6 or 4 mm, uniform over the domain (overlaps allowed: the list does not care),
// and `outside` more up to three cells beyond its edges, which the grid clamps into its edge cells.
Particles randomBeads(std::mt19937_64& rng, int n, int outside) {
  std::uniform_real_distribution<Real> ux(kXMin, kXMax), uy(kYMin, kYMax), uz(0, kGap), u01(0, 1);
  std::uniform_real_distribution<Real> beyond(-3 * kCutoff, 3 * kCutoff);
  Particles p;
  for (int i = 0; i < n + outside; ++i) {
    Vec3 x(ux(rng), uy(rng), uz(rng));
    if (i >= n) {
      const Real d = beyond(rng);
      if (u01(rng) < 0.5) x.x() = d < 0 ? kXMin + d : kXMax + d;
      else x.y() = d < 0 ? kYMin + d : kYMax + d;
    }
    const Real r = u01(rng) < 0.5 ? kMaxDiameter / 2 : 2e-3;
    p.add(0, i, r, 1e-3, x);
  }
  return p;
}

NeighbourList configured() {
  NeighbourList nl;
  nl.configure(kXMin, kXMax, kYMin, kYMax, kMaxDiameter, kSkin);
  return nl;
}

Real distance2(const Particles& p, std::size_t i, std::size_t j) {
  Real s = 0;
  for (int c = 0; c < 3; ++c) s += std::pow(p.pos[c][i] - p.pos[c][j], 2);
  return s;
}

// Brute force: every pair (i < j) with centre distance below `dist`.
Pairs pairsWithin(const Particles& p, Real dist) {
  Pairs out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (distance2(p, i, j) < dist * dist) out.emplace(static_cast<int>(i), static_cast<int>(j));
  return out;
}

// The list's slots as pairs, checking on the way the CSR layout, the owners and the partner lists.
Pairs slotsOf(const NeighbourList& nl, std::size_t n) {
  Pairs out;
  EXPECT_EQ(nl.start(0), 0);
  EXPECT_EQ(static_cast<std::size_t>(nl.start(n)), nl.slots());
  for (std::size_t i = 0; i < n; ++i)
    for (int k = nl.start(i); k < nl.start(i + 1); ++k) {
      const int j = nl.neighbours()[k];
      EXPECT_GT(j, static_cast<int>(i));
      EXPECT_LT(j, static_cast<int>(n));
      EXPECT_EQ(nl.slotOwners()[k], static_cast<int>(i));
      EXPECT_TRUE(out.emplace(static_cast<int>(i), j).second) << "pair " << i << "-" << j << " twice";
    }
  // Partner lists: the slots whose second bead is j, in increasing order, every slot exactly once.
  std::size_t partners = 0;
  for (std::size_t j = 0; j < n; ++j)
    for (int s = nl.partnerStart(j); s < nl.partnerStart(j + 1); ++s) {
      const int slot = nl.partnerSlots()[s];
      EXPECT_EQ(nl.neighbours()[slot], static_cast<int>(j));
      if (s > nl.partnerStart(j)) {
        EXPECT_LT(nl.partnerSlots()[s - 1], slot);
      }
      ++partners;
    }
  EXPECT_EQ(partners, nl.slots());
  return out;
}

// Right after a build: the slots are exactly the pairs within the cutoff.
void expectExact(const NeighbourList& nl, const Particles& p) {
  const Pairs want = pairsWithin(p, kCutoff), got = slotsOf(nl, p.size());
  EXPECT_EQ(got, want) << got.size() << " slots, " << want.size() << " pairs within the cutoff";
}

// Without a rebuild: every pair that can touch (centres closer than the largest diameter) is a slot.
void expectCovers(const NeighbourList& nl, const Particles& p) {
  const Pairs got = slotsOf(nl, p.size());
  for (const auto& pr : pairsWithin(p, kMaxDiameter))
    EXPECT_TRUE(got.count(pr)) << "touching pair " << pr.first << "-" << pr.second << " missing";
}

BeadRange allBeads(const Particles& p) { return {0, static_cast<long>(p.size())}; }

// Every bead moved by a random vector of length up to maxStep.
void jiggle(Particles& p, std::mt19937_64& rng, Real maxStep) {
  std::normal_distribution<Real> g(0, 1);
  std::uniform_real_distribution<Real> u01(0, 1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec3 d(g(rng), g(rng), g(rng));
    d *= maxStep * u01(rng) / d.norm();
    for (int c = 0; c < 3; ++c) p.pos[c][i] += d[c];
  }
}

TEST(NeighbourList, BuildFindsExactlyThePairsWithinTheCutoff) {
  for (const auto& [seed, n] : {std::pair{1u, 600}, std::pair{2u, 150}, std::pair{3u, 2000}}) {
    SCOPED_TRACE(seed);
    std::mt19937_64 rng(seed);
    Particles p = randomBeads(rng, n, 12);
    NeighbourList nl = configured();
    EXPECT_TRUE(nl.movedTooFar(p, allBeads(p)));  // never built
    nl.build(p);
    EXPECT_FALSE(nl.movedTooFar(p, allBeads(p)));
    expectExact(nl, p);
  }
}

// A random walk of every bead: movedTooFar says exactly whether some bead is more than skin/2 from where
// it was at the last build (brute force); until then every touching pair is a slot, and the rebuild it
// asks for is exact again.
TEST(NeighbourList, CoversTouchingPairsUntilARebuildIsDue) {
  std::mt19937_64 rng(7);
  Particles p = randomBeads(rng, 800, 8);
  NeighbourList nl = configured();
  nl.build(p);
  Particles atBuild = p;
  int rebuilds = 0;
  for (int step = 0; step < 40; ++step) {
    jiggle(p, rng, 0.15 * kSkin);
    Real worst2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      Real d2 = 0;
      for (int c = 0; c < 3; ++c) d2 += std::pow(p.pos[c][i] - atBuild.pos[c][i], 2);
      worst2 = std::max(worst2, d2);
    }
    const bool due = worst2 > 0.25 * kSkin * kSkin;
    ASSERT_EQ(nl.movedTooFar(p, allBeads(p)), due) << "step " << step;
    if (due) {
      nl.build(p);
      atBuild = p;
      ++rebuilds;
      expectExact(nl, p);
    } else {
      expectCovers(nl, p);
    }
  }
  // Steps of at most 0.15 skin: at least 4 between builds, and the walk passes skin/2 within 40.
  EXPECT_GE(rebuilds, 2);
  EXPECT_LE(rebuilds, 10);
  EXPECT_EQ(nl.builds(), rebuilds + 1);
}

TEST(NeighbourList, MovedTooFarTripsExactlyAtHalfTheSkin) {
  std::mt19937_64 rng(11);
  Particles p = randomBeads(rng, 300, 0);
  NeighbourList nl = configured();
  nl.build(p);
  const std::size_t b = 137;
  const Real x0 = p.pos[0][b], y0 = p.pos[1][b], z0 = p.pos[2][b];
  const BeadRange withB{128, 192}, withoutB{0, 128};
  p.pos[0][b] = x0 + 0.4999 * kSkin;
  EXPECT_FALSE(nl.movedTooFar(p, withB));
  p.pos[0][b] = x0 + 0.5001 * kSkin;
  EXPECT_TRUE(nl.movedTooFar(p, withB));
  EXPECT_TRUE(nl.movedTooFar(p, allBeads(p)));
  EXPECT_FALSE(nl.movedTooFar(p, withoutB));  // each block asks only about its own beads
  // The distance is in 3D: two components of 0.3 skin each make 0.42 skin, three make 0.52 skin.
  p.pos[0][b] = x0 + 0.3 * kSkin;
  p.pos[1][b] = y0 - 0.3 * kSkin;
  EXPECT_FALSE(nl.movedTooFar(p, withB));
  p.pos[2][b] = z0 + 0.3 * kSkin;
  EXPECT_TRUE(nl.movedTooFar(p, withB));
  p.pos[0][b] = x0, p.pos[1][b] = y0, p.pos[2][b] = z0;
  EXPECT_FALSE(nl.movedTooFar(p, allBeads(p)));
  nl.invalidate();
  EXPECT_TRUE(nl.movedTooFar(p, withoutB));  // an invalidated list is stale in every block
}

TEST(NeighbourList, ExactAfterBeadRemoval) {
  std::mt19937_64 rng(5);
  Particles p = randomBeads(rng, 500, 6);
  NeighbourList nl = configured();
  nl.build(p);
  for (int k = 0; k < 60; ++k) {
    const std::size_t i = std::uniform_int_distribution<std::size_t>(0, p.size() - 1)(rng);
    p.removeSwap(i, [](std::size_t, std::size_t) {});
  }
  // The bead set changed: stale even before World's invalidate().
  EXPECT_TRUE(nl.movedTooFar(p, {0, 1}));
  nl.invalidate();
  nl.build(p);
  expectExact(nl, p);
  // Removing the last bead (no swap) and the first one.
  p.removeSwap(p.size() - 1, [](std::size_t, std::size_t) {});
  p.removeSwap(0, [](std::size_t, std::size_t) {});
  nl.invalidate();
  nl.build(p);
  expectExact(nl, p);
}

// spatialOrder: a permutation that puts the beads column by column (left to right), each column bottom
// to top; after applying it and rebuilding the list is exact for the new indices.
TEST(NeighbourList, ExactAfterSpatialResort) {
  std::mt19937_64 rng(3);
  Particles p = randomBeads(rng, 900, 10);
  NeighbourList nl = configured();
  nl.build(p);
  for (int round = 0; round < 3; ++round) {
    std::vector<int> order;
    nl.spatialOrder(p, order);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> identity(p.size());
    std::iota(identity.begin(), identity.end(), 0);
    ASSERT_EQ(sorted, identity);
    // Beads inside the domain (the grid clamps the others) come in (column, row) order of the cells.
    std::pair<long, long> last{-1, -1};
    for (int i : order) {
      const Real x = p.pos[0][i], y = p.pos[1][i];
      if (x < kXMin || x > kXMax || y < kYMin || y > kYMax) continue;
      const std::pair<long, long> cell{static_cast<long>(std::floor((x - kXMin) / kCutoff)),
                                       static_cast<long>(std::floor((y - kYMin) / kCutoff))};
      EXPECT_LE(last, cell);
      last = cell;
    }
    const std::vector<int> ids(p.id.begin(), p.id.end());
    p.permute(order);
    for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(p.id[k], ids[order[k]]);
    nl.build(p);
    expectExact(nl, p);
    jiggle(p, rng, 2 * kSkin);  // far enough to reshuffle the cells before the next round
  }
}

}  // namespace
}  // namespace saw

namespace saw {
namespace {

// A layered cell 5 d deep: the grid gets cells across z (configureDepth) and the slots are still exactly
// the pairs within the cutoff, beads beyond the plates included (clamped into the edge cells), before and
// after a spatial re-sort; a monolayer's gap keeps one cell.
TEST(NeighbourList, A3DGridFindsExactlyThePairsWithinTheCutoff) {
  constexpr Real gap = 5 * kMaxDiameter;
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<Real> ux(kXMin, kXMax), uy(kYMin, kYMax), uz(-0.5 * kMaxDiameter, gap + 0.5 * kMaxDiameter),
      u01(0, 1);
  Particles p;
  for (int i = 0; i < 3000; ++i) p.add(0, i, u01(rng) < 0.5 ? kMaxDiameter / 2 : 2e-3, 1e-3, Vec3(ux(rng), uy(rng), uz(rng)));
  NeighbourList nl = configured();
  nl.configureDepth(gap);
  EXPECT_EQ(nl.depthCells(), 4);  // 30 mm over a 7.2 mm cutoff
  nl.build(p);
  expectExact(nl, p);
  std::vector<int> order;
  nl.spatialOrder(p, order);
  p.permute(order);
  nl.build(p);
  expectExact(nl, p);

  NeighbourList mono = configured();
  mono.configureDepth(kGap);
  EXPECT_EQ(mono.depthCells(), 1);
}

}  // namespace
}  // namespace saw
