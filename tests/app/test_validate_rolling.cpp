// The epsd2 case of `sawtooth validate liggghts` (app/studies/validate_rolling.h): the stop and the
// rock-back read from a synthetic trace; Sawtooth's bead against the closed form of rolling at the plastic
// limit, 7 v0² / (10 μ_r g), with epsd2 and with cdt, and the elastic rock-back of both against the
// springs' static deflections; and the LIGGGHTS deck (LIGGGHTS' bead: tests/app/test_validate.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "app/scene/scene_reader.h"
#include "app/studies/validate_rolling.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

Scene matched() { return readScene(std::string(SAWTOOTH_TEST_DATA) + "/../scenes/validation/matched.yaml", {}); }

// Decelerating at a from v0 until it stops at t_s, then swinging back by A (x_s - A/2 (1 - cos w(t - t_s))).
RollingTrace syntheticTrace(double v0, double a, double A, double w, double dt, double until) {
  RollingTrace t;
  const double ts = v0 / a, xs = v0 * ts - 0.5 * a * ts * ts;
  for (double time = dt; time <= until; time += dt) {
    t.t.push_back(time);
    if (time <= ts) {
      t.x.push_back(v0 * time - 0.5 * a * time * time);
      t.vx.push_back(v0 - a * time);
    } else {
      t.x.push_back(xs - 0.5 * A * (1 - std::cos(w * (time - ts))));
      t.vx.push_back(-0.5 * A * w * std::sin(w * (time - ts)));
    }
  }
  return t;
}

// Linear interpolation at a 1e-5 s sampling: the stop time within one sample, the distance within
// a dt² / 2 = 7e-12 m of the parabola's top; the rock-back is the swing's full A (the window holds 2.5 swings).
TEST(ValidateRolling, TheStopAndTheRockBackOfATrace) {
  const double v0 = 0.05, a = 0.14, A = 2e-7, w = 1600, dt = 1e-5;
  const RollingResult r = rollingResultOf(syntheticTrace(v0, a, A, w, dt, v0 / a + 0.02), 0);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_NEAR(r.stopTime, v0 / a, dt);
  EXPECT_NEAR(r.stopDistance, v0 * v0 / (2 * a), 1e-10);
  EXPECT_NEAR(r.rockBack, A, 1e-3 * A);
  // Never stopping, or ending inside the window: no value, and why.
  EXPECT_FALSE(rollingResultOf(syntheticTrace(v0, a, A, w, dt, 0.5 * v0 / a), 0).error.empty());
  const RollingResult cut = rollingResultOf(syntheticTrace(v0, a, A, w, dt, v0 / a + 0.001), 0);
  EXPECT_TRUE(std::isnan(cut.rockBack));
  EXPECT_FALSE(cut.error.empty());
}

// Rolling without slip under the torque μ_r R m g: a = 5/7 μ_r g, the stop at 7 v0² / (10 μ_r g) = 8.92 mm
// for the matched scene's μ_r = 0.02 and v0 = 0.05 m/s, after 7 v0 / (5 μ_r g) = 0.357 s. Both laws reach
// the same constant torque (epsd2 once its spring has loaded, in ~1 ms). 1e-3 bounds the stop's detection
// (one step in 35,700) and the wall spring's compliance (tests/sim/test_rolling.cpp), and the ratio δ/R =
// 1.1e-3 by which a lever arm taken elsewhere in the contact would move the distance.
TEST(ValidateRolling, SawtoothStopsWhereTheConstantTorqueSays) {
  const Scene base = matched();
  const RollingCase c;
  const double muR = base.model.rollingFriction, g = base.model.gravity;
  const double expected = 7 * c.speed * c.speed / (10 * muR * g);
  for (RollingLaw law : {RollingLaw::Epsd2, RollingLaw::ConstantTorque}) {
    SCOPED_TRACE(law == RollingLaw::Epsd2 ? "epsd2" : "cdt");
    const RollingResult r = rollingResultOf(sawtoothRollingTrace(rollingScene(base, law), c), c.x0);
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_NEAR(r.stopDistance, expected, 1e-3 * expected);
    EXPECT_NEAR(r.stopTime, 7 * c.speed / (5 * muR * g), 1e-3 * 7 * c.speed / (5 * muR * g));
  }
}

// After the stop both springs unload. Rolling without slip while decelerating, the rolling spring holds
// M = μ_r R m g and the wall's tangential spring F_t = m a = 5/7 μ_r m g; with s = μ_r m g / k_t (k_t =
// 8 G* √(R δ) of the wall contact, k_r = k_t R²) their release moves the centre back by R M / k_r + F_t / k_t
// = s + 5/7 s = 12/7 s at equilibrium, which the stopped bead overshoots (no rolling dashpot): one undamped
// mode would swing to twice that, 24/7 s; two modes can add a little more, so the rock-back lies in
// [12/7 s, 4 s]. cdt has no rolling spring: only the tangential spring's 5/7 s, swinging to at most about
// twice that, 10/7 s, below epsd2's 12/7 s.
TEST(ValidateRolling, TheRollingSpringSwingsTheStoppedBeadBack) {
  const Scene base = matched();
  const RollingCase c;
  const RollingResult epsd2 = rollingResultOf(sawtoothRollingTrace(rollingScene(base, RollingLaw::Epsd2), c), c.x0);
  const RollingResult cdt = rollingResultOf(sawtoothRollingTrace(rollingScene(base, RollingLaw::ConstantTorque), c), c.x0);
  ASSERT_TRUE(epsd2.error.empty() && cdt.error.empty()) << epsd2.error << cdt.error;
  const Species& sp = base.species[c.species];
  const double m = sp.density * M_PI * std::pow(sp.diameter, 3) / 6, R = sp.diameter / 2, g = base.model.gravity;
  const double Estar = base.solver.stiffnessCap, nu = 0.30;  // the cap is below every real E* (matched.yaml)
  const double Gstar = Estar * (1 - nu) / (2 * (2 - nu));
  const double delta = std::pow(m * g / (4.0 / 3.0 * Estar * std::sqrt(R)), 2.0 / 3.0);
  const double kt = 8 * Gstar * std::sqrt(R * delta), s = base.model.rollingFriction * m * g / kt;
  EXPECT_GT(epsd2.rockBack, 12.0 / 7.0 * s);
  EXPECT_LT(epsd2.rockBack, 4 * s);
  EXPECT_LT(cdt.rockBack, 12.0 / 7.0 * s);
}

TEST(ValidateRolling, TheDeckRollsTheBeadOnAFloorPlaneWithEpsd2) {
  const Scene s = rollingScene(matched(), RollingLaw::Epsd2);
  const RollingCase c;
  const RollingDeck d = liggghtsRollingDeck(s, c);
  for (const char* part : {"rolling_friction epsd2", "coefficientRollingFriction", "fix gravity all gravity 9.81",
                           "yplane 0.0", "fix trace all print 1", "read_data rolling.data", "timestep 1.0000000000000001e-05"})
    EXPECT_NE(d.deck.find(part), std::string::npos) << part << "\n" << d.deck;
  EXPECT_NE(d.deck.find("run " + std::to_string(rollingSteps(s, c))), std::string::npos);
  // ω_z = -v0 / R = -16.67 rad/s: rolling without slip in +x.
  EXPECT_NE(d.data.find("-16.66666666666666"), std::string::npos) << d.data;
  const RollingTrace t = liggghtsRollingTrace("step x vx\n1 0.1 0.05\n2 0.10000049 0.0499986\n", 1e-5);
  ASSERT_EQ(t.t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.t[1], 2e-5);
  EXPECT_DOUBLE_EQ(t.x[1], 0.10000049);
}

}  // namespace
}  // namespace saw
