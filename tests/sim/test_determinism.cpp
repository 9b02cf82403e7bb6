// Determinism (STYLE.md 15): the same scene twice, and with 1 and 2 threads, gives the same state hash.
#include <gtest/gtest.h>

#include <cstdint>

#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

// ~200 beads from the seeded random lattice, softened to the paper's dt (E'_cap = 2e7 Pa at dt = 1e-5 s,
// docs/MODEL.md §2.6) so that 2000 steps include the fall onto the teeth, bead-bead contacts, friction and
// (after 10 ms of settling) the drive.
// perSpecies = 320 (640 beads) is above kMinBeadsPerThreadedLoop, so a threaded run really runs the
// threaded step (blocks, barriers, spatial re-sorting at every build).
Scene latticeScene(int threads, int perSpecies = 100) {
  Scene s = paperDefaultScene();
  s.species[test::kSteel].count = perSpecies;
  s.species[test::kPlastic].count = perSpecies;
  s.solver.dt = 1e-5;
  s.solver.stiffnessCap = 2e7;
  s.solver.settleTime = 0.01;
  s.solver.seed = 12345;
  s.solver.threads = threads;
  return s;
}

// How the steps are driven: one step() at a time (a team of threads per step), or one advanceSteps call
// (one team for the whole series, including the drive-start force re-evaluation inside the team).
enum class Drive { StepByStep, OneSeries };

std::uint64_t run(int threads, long steps, int perSpecies = 100, Drive drive = Drive::StepByStep) {
  World w(latticeScene(threads, perSpecies), InitialFill::RandomLattice);
  if (drive == Drive::OneSeries)
    w.advanceSteps(steps);
  else
    for (long k = 0; k < steps; ++k) w.step();
  EXPECT_EQ(w.steps(), steps);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  EXPECT_GT(w.time(), 0) << "the drive never started";
  // Builds at steps 0 and 1049, then 1397, ... (the slow sanitizer build runs 1200 steps): every run
  // crosses at least one rebuild, which re-sorts the bead order of the 640-bead scene.
  EXPECT_GE(w.diagnostics().neighbourBuilds, 2) << "the run must cross a rebuild after the first build";
  return w.stateHash();
}

TEST(Determinism, SameSceneSameHash) {
  const long steps = test::slowBuild() ? 1200 : 2000;
  const std::uint64_t a = run(1, steps), b = run(1, steps);
  EXPECT_EQ(a, b);
  // The hash does see the state: one step more changes it.
  EXPECT_NE(a, run(1, steps + 1));
}

TEST(Determinism, ThreadCountDoesNotChangeTheHash) {
  static_assert(2 * 320 >= kMinBeadsPerThreadedLoop);
  const long steps = test::slowBuild() ? 1200 : 2000;
  const std::uint64_t one = run(1, steps, 320);
  EXPECT_EQ(one, run(2, steps, 320));
  // Three threads: blocks whose edges fall elsewhere in the bead order.
  EXPECT_EQ(one, run(3, steps, 320));
}

// advanceSteps runs the whole series in one team of threads; it must give what step() by step() gives.
TEST(Determinism, OneTeamForTheSeriesGivesTheSameHash) {
  const long steps = test::slowBuild() ? 1200 : 2000;
  const std::uint64_t stepwise = run(1, steps, 320);
  EXPECT_EQ(stepwise, run(1, steps, 320, Drive::OneSeries));
  EXPECT_EQ(stepwise, run(2, steps, 320, Drive::OneSeries));
  EXPECT_EQ(stepwise, run(3, steps, 320, Drive::OneSeries));
}

// A different seed gives a different lattice mixture (the seed is used).
TEST(Determinism, SeedMatters) {
  Scene a = latticeScene(1), b = latticeScene(1);
  b.solver.seed = 54321;
  EXPECT_NE(World(a, InitialFill::RandomLattice).stateHash(), World(b, InitialFill::RandomLattice).stateHash());
}

// Hertz-Mindlin between beads with cdt rolling resistance: the pair springs are keyed by bead ids and
// written per slot by the slot's owner, so 1, 2 and 3 threads give the same state hash; the state must
// hold pair springs (the hash covers them).
TEST(Determinism, MindlinThreadCountDoesNotChangeTheHash) {
  // 1500 steps in every build: the lattice's beads first touch after ~1300 steps, so a shorter run holds
  // no spring and its hash would not test them.
  const long steps = 1500;
  auto mindlinRun = [&](int threads) {
    Scene s = latticeScene(threads, 320);
    s.model.tangential = TangentialLaw::Mindlin;
    s.model.rolling = RollingLaw::ConstantTorque;
    s.model.rollingFriction = 0.05;
    World w(s, InitialFill::RandomLattice);
    w.advanceSteps(steps);
    EXPECT_FALSE(w.aborted()) << w.abortReason();
    EXPECT_GT(w.state().contacts.pairs.size(), 0u);
    return w.stateHash();
  };
  const std::uint64_t one = mindlinRun(1);
  EXPECT_EQ(one, mindlinRun(2));
  EXPECT_EQ(one, mindlinRun(3));
}

// Hertz-Mindlin at the walls and plates too: the wall springs of a bead are written by the thread that owns
// the bead, keyed by wall feature, so 1, 2 and 3 threads give the same hash; the state must hold wall
// springs (the hash covers them).
TEST(Determinism, WallMindlinThreadCountDoesNotChangeTheHash) {
  const long steps = 1500;  // as above: the first bead-bead contacts come after ~1300 steps
  auto mindlinRun = [&](int threads) {
    Scene s = latticeScene(threads, 320);
    s.model.tangential = TangentialLaw::Mindlin;
    s.model.wallTangential = WallTangentialLaw::Mindlin;
    World w(s, InitialFill::RandomLattice);
    w.advanceSteps(steps);
    EXPECT_FALSE(w.aborted()) << w.abortReason();
    EXPECT_GT(w.state().contacts.walls.size(), 0u);
    return w.stateHash();
  };
  const std::uint64_t one = mindlinRun(1);
  EXPECT_EQ(one, mindlinRun(2));
  EXPECT_EQ(one, mindlinRun(3));
}

// The epsd2 rolling spring keeps 3 more reals per contact after the tangential spring's (6 per bead pair and
// per bead-wall contact, with Hertz-Mindlin or with Hooke-Cundall-Strack everywhere), kept per slot and per
// wall entry like the springs: 1, 2 and 3 threads give the same hash, and the state holds
// both kinds of history (two records of three reals per contact).
TEST(Determinism, RollingSpringHistoryThreadCountDoesNotChangeTheHash) {
  const long steps = 1500;  // as above: the first bead-bead contacts come after ~1300 steps
  for (const NormalLaw normal : {NormalLaw::Hertz, NormalLaw::Hooke}) {
    SCOPED_TRACE(normal == NormalLaw::Hertz ? "hertz, mindlin" : "hooke, cundall_strack");
    auto epsd2Run = [&](int threads) {
      Scene s = latticeScene(threads, 320);
      s.model.normal = normal;
      s.model.tangential = normal == NormalLaw::Hertz ? TangentialLaw::Mindlin : TangentialLaw::CundallStrack;
      s.model.wallTangential = normal == NormalLaw::Hertz ? WallTangentialLaw::Mindlin : WallTangentialLaw::CundallStrack;
      s.model.rolling = RollingLaw::Epsd2;
      s.model.rollingFriction = 0.05;
      World w(s, InitialFill::RandomLattice);
      w.advanceSteps(steps);
      EXPECT_FALSE(w.aborted()) << w.abortReason();
      const ContactHistoryState& h = w.state().contacts;
      EXPECT_GT(h.pairs.size(), 0u);
      EXPECT_GT(h.walls.size(), 0u);
      EXPECT_EQ(h.pairs.size() % 2, 0u) << "two records per contact";
      return w.stateHash();
    };
    const std::uint64_t one = epsd2Run(1);
    EXPECT_EQ(one, epsd2Run(2));
    EXPECT_EQ(one, epsd2Run(3));
  }
}

}  // namespace
}  // namespace saw
