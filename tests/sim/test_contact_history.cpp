// Contact history keyed by bead ids (sim/contact_history.h): it survives a neighbour rebuild after the
// beads are re-sorted (each slot finds its id pair, the orientation flips with the slot's bead order), a
// removed bead takes its history with it, and the canonical state restores it exactly; with 3 reals per
// contact (Mindlin) and with 6 (Mindlin and epsd2 rolling: two records per contact in the state).
#include <gtest/gtest.h>

#include <utility>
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

// Real c of a contact's history: a distinct multiple of its spring.
Real factor(int c) { return (c % 2 ? -1.0 : 1.0) * (c + 1); }

HistoryLayout layoutOf(int pairReals, int wallReals) {
  HistoryLayout l;
  l.pairReals = pairReals;
  l.wallReals = wallReals;
  return l;
}

void fill(ContactHistory& h, const Row& r) {
  for (std::size_t k = 0; k < r.nl.slots(); ++k) {
    const Real s = springOf(id(r.p, r.nl.slotOwners()[k]), id(r.p, r.nl.neighbours()[k]));
    for (std::size_t c = 0; c < h.pairHistory.size(); ++c) h.pairHistory[c][k] = factor(static_cast<int>(c)) * s;
  }
}

// Every slot holds the history of its oriented id pair, exactly.
void expectSprings(const ContactHistory& h, const Row& r, int missing = -1) {
  ASSERT_EQ(h.pairHistory.size(), static_cast<std::size_t>(h.layout().pairReals));
  ASSERT_EQ(h.pairHistory[0].size(), r.nl.slots());
  for (std::size_t k = 0; k < r.nl.slots(); ++k) {
    const int a = id(r.p, r.nl.slotOwners()[k]), b = id(r.p, r.nl.neighbours()[k]);
    const Real s = a == missing || b == missing ? 0 : springOf(a, b);
    for (std::size_t c = 0; c < h.pairHistory.size(); ++c)
      EXPECT_EQ(h.pairHistory[c][k], factor(static_cast<int>(c)) * s) << a << "-" << b << " real " << c;
  }
}

class ContactHistoryReals : public ::testing::TestWithParam<int> {};

TEST_P(ContactHistoryReals, SurvivesAResortAndRebuild) {
  Row r;
  ContactHistory h;
  h.configure(layoutOf(GetParam(), 0));
  h.attach(r.p, r.nl);
  ASSERT_GE(r.nl.slots(), 3u);
  fill(h, r);
  h.detach(r.p, r.nl);
  r.p.permute({3, 1, 0, 2});  // every pair changes slot, some change their order
  r.nl.build(r.p);
  h.attach(r.p, r.nl);
  expectSprings(h, r);
}

TEST_P(ContactHistoryReals, RemovedBeadTakesItsHistory) {
  Row r;
  ContactHistory h;
  h.configure(layoutOf(GetParam(), 0));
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

TEST_P(ContactHistoryReals, StateRestoresTheHistoryExactly) {
  const int reals = GetParam();
  const std::size_t records = static_cast<std::size_t>(recordsPerContact(reals));
  Row r;
  ContactHistory h;
  h.configure(layoutOf(reals, reals));
  h.attach(r.p, r.nl);
  for (int k = 0; k < 4; ++k) h.forEachBeadArray(AppendBead{});
  fill(h, r);
  // One wall contact of bead 2, entry 0, every real set; one of bead 3, entry 1.
  h.wallKey[kWallSprings * 2] = kPlateLowKey;
  h.wallKey[kWallSprings * 3 + 1] = 7;
  for (int c = 0; c < reals; ++c) {
    h.wallHistory[static_cast<std::size_t>(reals * kWallSprings * 2 + c)] = 1.5e-7 * factor(c);
    h.wallHistory[static_cast<std::size_t>(reals * (kWallSprings * 3 + 1) + c)] = -2.5e-7 * factor(c);
  }
  const ContactHistoryState s = h.state(r.p, r.nl);
  EXPECT_EQ(s.pairs.size(), r.nl.slots() * records);
  ASSERT_EQ(s.walls.size(), 2 * records);
  EXPECT_EQ(s.walls[0].bead, 2);
  EXPECT_EQ(s.walls[records].bead, 3);
  ContactHistory restored;
  restored.configure(layoutOf(reals, reals));
  restored.restore(s, r.p.size());
  restored.attach(r.p, r.nl);
  expectSprings(restored, r);
  // The second wall contact moves to its bead's first entry (entries fill from the first).
  std::vector<int> keys(h.wallKey.begin(), h.wallKey.end());
  std::vector<Real> wall(h.wallHistory.begin(), h.wallHistory.end());
  std::swap(keys[kWallSprings * 3], keys[kWallSprings * 3 + 1]);
  for (int c = 0; c < reals; ++c)
    std::swap(wall[static_cast<std::size_t>(reals * kWallSprings * 3 + c)],
              wall[static_cast<std::size_t>(reals * (kWallSprings * 3 + 1) + c)]);
  EXPECT_EQ(std::vector<int>(restored.wallKey.begin(), restored.wallKey.end()), keys);
  EXPECT_EQ(std::vector<Real>(restored.wallHistory.begin(), restored.wallHistory.end()), wall);
}

// 3 reals: one record per contact (Mindlin); 6: two (Mindlin and epsd2); 4: two, the last padded.
INSTANTIATE_TEST_SUITE_P(Reals, ContactHistoryReals, ::testing::Values(3, 4, 6));

}  // namespace
}  // namespace saw
