// The simulation state is complete: 2N steps give the same state hash as N steps, a save to bytes, a
// load into a new World and N steps (any integrator, 1 and 2 threads, gates opening and the inlet
// inserting inside the interval). The state hash is the hash of the state's bytes, so equal hashes
// mean equal states, not only equal positions.
#include <gtest/gtest.h>

#include <cstdint>

#include "sim/hash.h"
#include "sim/sim_error.h"
#include "sim/sim_state.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

// 640 beads (above kMinBeadsPerThreadedLoop, so two threads really split the work and the bead order
// is re-sorted at rebuilds), softened to dt = 1e-5 s (docs/MODEL.md §2.6); gates open at t = 2 ms,
// 7 ms after the drive starts at the end of the 5 ms settling.
Scene gatedScene(Integrator integrator, int threads) {
  Scene s = paperDefaultScene();
  s.species[test::kSteel].count = 320;
  s.species[test::kPlastic].count = 320;
  s.solver.dt = 1e-5;
  s.solver.stiffnessCap = 2e7;
  s.solver.settleTime = 0.005;
  s.solver.seed = 777;
  s.solver.threads = threads;
  s.solver.integrator = integrator;
  s.container.left.openTime = s.container.right.openTime = 0.002;
  s.inlet.enabled = true;
  return s;
}

std::uint64_t straight(const Scene& s, long steps) {
  World w(s, InitialFill::RandomLattice);
  w.advanceSteps(steps);
  EXPECT_FALSE(w.aborted()) << w.abortReason();
  return w.stateHash();
}

std::uint64_t saveLoadContinue(const Scene& s, long first, long second) {
  std::string bytes;
  {
    World w(s, InitialFill::RandomLattice);
    w.advanceSteps(first);
    bytes = serializeState(w.state());
  }
  World resumed(s, deserializeState(bytes));
  EXPECT_EQ(resumed.steps(), first);
  resumed.advanceSteps(second);
  EXPECT_FALSE(resumed.aborted()) << resumed.abortReason();
  return resumed.stateHash();
}

class StateRoundTrip : public ::testing::TestWithParam<std::tuple<Integrator, int>> {};

TEST_P(StateRoundTrip, SplitRunEqualsStraightRun) {
  const auto [integrator, threads] = GetParam();
  const Scene s = gatedScene(integrator, threads);
  // 1400 steps: settling ends at step 500, the gates open at step 700; the split at 650 falls between.
  const long n = test::slowBuild() ? 500 : 700;
  const std::uint64_t whole = straight(s, 2 * n);
  EXPECT_EQ(whole, saveLoadContinue(s, n - 50, n + 50));
  // A split in the settling phase, before the first force evaluation, and right at the drive start.
  EXPECT_EQ(whole, saveLoadContinue(s, 0, 2 * n));
  EXPECT_EQ(whole, saveLoadContinue(s, 500, 2 * n - 500));
}

// Mindlin springs between beads and at the walls are part of the state: a save and load at a step where
// many contacts hold one (and across the gate opening, which clears the wall springs) continues bit for bit.
TEST(StateRoundTrip, MindlinSpringsAcrossTheSplit) {
  Scene s = gatedScene(Integrator::Gear5, 2);
  s.model.tangential = TangentialLaw::Mindlin;
  s.model.wallTangential = WallTangentialLaw::Mindlin;
  s.model.damping = DampingMode::Liggghts;
  // 700 steps in every build: the beads of the lattice first touch after ~600 steps, and a shorter run
  // (as the other round trips take under the sanitizers) would hold no spring to carry across.
  const long n = 700;
  World whole(s, InitialFill::RandomLattice);
  whole.advanceSteps(2 * n);
  ASSERT_FALSE(whole.aborted()) << whole.abortReason();
  const SimState st = whole.state();
  EXPECT_GT(st.contacts.pairs.size() + st.contacts.walls.size(), 0u) << "the run must hold springs";
  EXPECT_EQ(whole.stateHash(), saveLoadContinue(s, n - 50, n + 50));
}

INSTANTIATE_TEST_SUITE_P(IntegratorsAndThreads, StateRoundTrip,
                         ::testing::Combine(::testing::Values(Integrator::Verlet, Integrator::Gear5),
                                            ::testing::Values(1, 2)));

// Beads leave through the open gate and the inlet puts new ones in; the split falls between an exit
// and the insertion that replaces it, so exit records, pending counts and the inlet's random numbers
// must all be in the state.
TEST(StateRoundTrip, ExitsAndInsertionsAcrossTheSplit) {
  for (const Integrator integrator : {Integrator::Verlet, Integrator::Gear5}) {
    Scene s = test::flatFloorScene();
    s.solver.dt = 1e-5;
    s.solver.stiffnessCap = 2e7;
    s.container.left.openTime = 0;
    s.container.left.enabled = true;
    s.inlet.enabled = true;
    s.solver.integrator = integrator;
    auto place = [&](World& w) {
      const Real y = s.container.left.lower + 0.5 * s.container.left.opening;
      // Three beads flying out of the left gate, one after the other, and two resting on the floor.
      for (int k = 0; k < 3; ++k) w.addBead(k % 2, Vec3(0.004 + 0.008 * k, y, s.container.gap / 2), Vec3(-2, 0, 0));
      w.addBead(0, Vec3(0.2, 0.003, s.container.gap / 2));
      w.addBead(1, Vec3(0.25, 0.003, s.container.gap / 2));
    };
    World whole(s, InitialFill::Empty);
    place(whole);
    whole.advanceSteps(1200);
    ASSERT_FALSE(whole.aborted()) << whole.abortReason();
    ASSERT_GE(whole.counts().exited[0][0] + whole.counts().exited[0][1], 3) << "the beads must leave";
    ASSERT_GE(whole.counts().inserted, 1) << "the inlet must insert inside the interval";

    World first(s, InitialFill::Empty);
    place(first);
    first.advanceSteps(450);
    World second(s, deserializeState(serializeState(first.state())));
    second.advanceSteps(750);
    EXPECT_EQ(whole.stateHash(), second.stateHash()) << test::name(integrator);
    EXPECT_EQ(whole.counts().inserted, second.counts().inserted);
  }
}

TEST(StateBytes, DamagedBytesAreRefused) {
  World w(gatedScene(Integrator::Gear5, 1), InitialFill::RandomLattice);
  w.advanceSteps(10);
  const std::string bytes = serializeState(w.state());
  EXPECT_EQ(serializeState(deserializeState(bytes)), bytes);
  EXPECT_THROW(deserializeState(bytes.substr(0, bytes.size() / 2)), SimError);
  EXPECT_THROW(deserializeState(bytes + "x"), SimError);
  std::string otherLayout = bytes;
  otherLayout[0] ^= 0x7f;
  EXPECT_THROW(deserializeState(otherLayout), SimError);
}

// The state hash is defined as the FNV-1a of the state's bytes (sim/sim_state.h); the hasher walks the same
// field list without building them, and must give exactly that value.
TEST(StateBytes, TheHashIsTheHashOfTheBytes) {
  Scene s = gatedScene(Integrator::Gear5, 1);
  s.model.tangential = TangentialLaw::Mindlin;
  s.model.wallTangential = WallTangentialLaw::Mindlin;
  s.model.damping = DampingMode::Liggghts;
  World w(s, InitialFill::RandomLattice);
  w.advanceSteps(1400);  // past the lattice's first contacts (StateRoundTrip.MindlinSpringsAcrossTheSplit)
  const SimState st = w.state();
  EXPECT_GT(st.contacts.pairs.size() + st.contacts.walls.size(), 0u) << "the hash must cover springs";
  EXPECT_EQ(w.stateHash(), fnv1a64(serializeState(st)));
  EXPECT_EQ(stateHash(st), fnv1a64(serializeState(st)));
}

// Every per-bead array must hold one entry per bead (the optional ones: none, or one per bead); a state
// with one entry missing in any of them is refused rather than read past its end.
TEST(StateBytes, ABeadArrayOfAnotherLengthIsRefused) {
  World w(gatedScene(Integrator::Gear5, 1), InitialFill::RandomLattice);
  w.advanceSteps(10);
  const SimState good = w.state();
  ASSERT_TRUE(good.neighbours.valid);
  EXPECT_NO_THROW(deserializeState(serializeState(good)));
  std::vector<SimState> bad(4, good);
  bad[0].beads.minStepsPerCollision.pop_back();
  bad[1].beads.id.pop_back();
  bad[2].integrator.rot[4][2].pop_back();
  bad[3].neighbours.positionsAtBuild[1].pop_back();
  for (const SimState& b : bad) EXPECT_THROW(deserializeState(serializeState(b)), SimError);
}

// A restart under a new time step (World::adoptChangedSettings) keeps the time and rescales Gear's scaled
// derivatives r_k = dt^k x^(k) / k!. Gear is exact in free fall, so a bead falling from rest follows
// y0 - g t^2 / 2 across the change only if the rescaling is right (unscaled, r2 = g dt^2 / 2 of the old
// step gives a velocity error of ~0.7 g (dt_old^2 - dt^2) / (2 dt), here ~5e-5 m/s).
TEST(StateRestart, ANewTimeStepKeepsTheTimeAndGearsFreeFall) {
  Scene s = test::flatFloorScene();
  s.solver.integrator = Integrator::Gear5;
  s.solver.dt = 1e-5;
  const Real y0 = 0.15, g = s.model.gravity;
  World first(s, InitialFill::Empty);
  first.addBead(0, Vec3(0.1, y0, s.container.gap / 2));
  first.setStartTime(0);
  first.advanceSteps(1000);
  Scene finer = s;
  finer.solver.dt = 0.5e-5;
  World second(finer, first.state());
  second.adoptChangedSettings(s.solver.dt, true);
  EXPECT_EQ(second.time(), first.time());
  second.advanceSteps(2000);
  const Real t = second.time();
  EXPECT_NEAR(t, 0.02, 1e-15);
  // Rounding of ~3000 steps of positions ~0.15 m: far below 1e-11 m; the unscaled error is ~5e-7 m.
  EXPECT_NEAR(second.particles().pos[1][0], y0 - 0.5 * g * t * t, 1e-11);
  EXPECT_NEAR(second.particles().vel[1][0], -g * t, 1e-9);
}

}  // namespace
}  // namespace saw
