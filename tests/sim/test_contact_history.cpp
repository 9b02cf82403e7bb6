// Contact springs keyed by bead ids (sim/contact_history.h): they survive a neighbour rebuild after the
// beads are re-sorted (each slot finds its id pair, the orientation flips with the slot's bead order), a
// removed bead takes its springs with it, and the canonical state restores them exactly.
#include <gtest/gtest.h>

#include <vector>

#include "sim/contact_history.h"
#include "sim/neighbour_list.h"
#include "sim/particles.h"

namespace saw {
namespace {

// Four touching beads in a row, ids 10..13, and their neighbour list.
struct Row {
  Particles p;
  NeighbourList nl;
  Row() {
    for (int k = 0; k < 4; ++k) p.add(0, 10 + k, 3e-3, 1e-3, Vec3(0.01 + 0.0059 * k, 0.01, 0.003));
    nl.configure(0, 0.05, 0, 0.05, 6e-3, 1.2e-3);
    nl.build(p);
  }
};

// A spring that depends on the oriented id pair only, and is reversed with it, as a physical spring is.
Real springOf(int first, int second) { return 0.25 * (first - second) + 1e-3 * (first * first - second * second); }

int id(const Particles& p, int index) { return p.id[static_cast<std::size_t>(index)]; }

void fill(ContactHistory& h, const Row& r) {
  for (std::size_t k = 0; k < r.nl.slots(); ++k) {
    const Real s = springOf(id(r.p, r.nl.slotOwners()[k]), id(r.p, r.nl.neighbours()[k]));
    h.pairSpring[0][k] = s;
    h.pairSpring[1][k] = -2 * s;
    h.pairSpring[2][k] = 3 * s;
  }
}

// Every slot holds the spring of its oriented id pair, exactly.
void expectSprings(const ContactHistory& h, const Row& r, int missing = -1) {
  ASSERT_EQ(h.pairSpring[0].size(), r.nl.slots());
  for (std::size_t k = 0; k < r.nl.slots(); ++k) {
    const int a = id(r.p, r.nl.slotOwners()[k]), b = id(r.p, r.nl.neighbours()[k]);
    const Real s = a == missing || b == missing ? 0 : springOf(a, b);
    EXPECT_EQ(h.pairSpring[0][k], s) << a << "-" << b;
    EXPECT_EQ(h.pairSpring[1][k], -2 * s);
    EXPECT_EQ(h.pairSpring[2][k], 3 * s);
  }
}

TEST(MindlinHistory, SurvivesAResortAndRebuild) {
  Row r;
  ContactHistory h;
  h.configure(true, false);
  h.attach(r.p, r.nl);
  ASSERT_GE(r.nl.slots(), 3u);
  fill(h, r);
  h.detach(r.p, r.nl);
  r.p.permute({3, 1, 0, 2});  // every pair changes slot, some change their order
  r.nl.build(r.p);
  h.attach(r.p, r.nl);
  expectSprings(h, r);
}

TEST(MindlinHistory, RemovedBeadTakesItsSprings) {
  Row r;
  ContactHistory h;
  h.configure(true, false);
  h.attach(r.p, r.nl);
  fill(h, r);
  h.detach(r.p, r.nl);
  h.forgetBead(11);
  r.p.removeSwap(1, [](std::size_t, std::size_t) {});
  r.p.add(0, 11, 3e-3, 1e-3, Vec3(0.01 + 0.0059, 0.01, 0.003));  // a new bead with the same id: no spring
  r.nl.build(r.p);
  h.attach(r.p, r.nl);
  expectSprings(h, r, 11);
}

TEST(MindlinHistory, StateRestoresTheSpringsExactly) {
  Row r;
  ContactHistory h;
  h.configure(true, true);
  h.attach(r.p, r.nl);
  for (int k = 0; k < 4; ++k) h.forEachBeadArray(AppendBead{});
  fill(h, r);
  h.wallKey[kWallSprings * 2] = kPlateLowKey;
  h.wallSpring[3 * kWallSprings * 2 + 1] = 1.5e-7;
  const ContactHistoryState s = h.state(r.p, r.nl);
  EXPECT_EQ(s.pairs.size(), r.nl.slots());
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].bead, 2);
  ContactHistory restored;
  restored.configure(true, true);
  restored.restore(s, r.p.size());
  restored.attach(r.p, r.nl);
  expectSprings(restored, r);
  EXPECT_EQ(restored.wallKey, h.wallKey);
  EXPECT_EQ(restored.wallSpring, h.wallSpring);
}

}  // namespace
}  // namespace saw
