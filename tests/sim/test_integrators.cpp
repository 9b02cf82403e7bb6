// Each integrator alone on one bead in a harmonic well, x'' = -w^2 x - 2 zeta w x', with the force set by
// the test between predict and correct, as World sets it: the order of the global error against dt
// (docs/MODEL.md §2.1, §2.2) and the bounded energy of Verlet. The error is measured in phase space,
// |(x - x_exact, (v - v_exact) / w)|, so that neither a phase nor an amplitude error can hide at a
// turning point or a zero crossing. Slopes are log2(error(dt) / error(dt/2)); each tolerance is set
// from the size of the next term of the error expansion at the coarsest dt used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "sim/integrator.h"
#include "sim/particles.h"

namespace saw {
namespace {

constexpr Real kOmega = 2 * kPi;  // 1 Hz: a period is 1 s
constexpr Real kAmplitude = 1e-3;  // [m]
constexpr Real kMass = 1e-3;       // [kg]

struct Oscillator {
  Real zeta = 0;  // damping ratio
  Real x0 = kAmplitude, v0 = 0;
};

struct PhasePoint {
  Real x = 0, v = 0;
};

// The exact solution at time t, and the exact flow run backwards by t (a 2x2 linear map).
struct ExactFlow {
  Real a00, a01, a10, a11;  // (x(t), v(t)) = A (x(0), v(0))
  ExactFlow(Real t, Real zeta) {
    const Real s = zeta * kOmega, wd = kOmega * std::sqrt(1 - zeta * zeta), e = std::exp(-s * t);
    const Real c = std::cos(wd * t), sn = std::sin(wd * t);
    a00 = e * (c + s / wd * sn);
    a01 = e * sn / wd;
    a10 = -e * kOmega * kOmega / wd * sn;
    a11 = e * (c - s / wd * sn);
  }
  PhasePoint forward(PhasePoint p) const { return {a00 * p.x + a01 * p.v, a10 * p.x + a11 * p.v}; }
  PhasePoint backward(PhasePoint p) const {
    const Real det = a00 * a11 - a01 * a10;
    return {(a11 * p.x - a01 * p.v) / det, (-a10 * p.x + a00 * p.v) / det};
  }
};

Real phaseDistance(PhasePoint a, PhasePoint b) { return std::hypot(a.x - b.x, (a.v - b.v) / kOmega); }

void setForce(Particles& p, const Oscillator& o) {
  p.force[0][0] = -kMass * (kOmega * kOmega * p.pos[0][0] + 2 * o.zeta * kOmega * p.vel[0][0]);
}

// (x, v) after each whole period in `periods`, at stepsPerPeriod steps per period.
template <class Scheme>
std::map<int, PhasePoint> integrate(const Oscillator& o, int stepsPerPeriod, std::vector<int> periods) {
  Particles p;
  p.add(0, 0, 3e-3, kMass, Vec3(o.x0, 0, 0));
  p.vel[0][0] = o.v0;
  const IntegratorConfig cfg{1.0 / stepsPerPeriod, true, false};
  Scheme integ(cfg);
  const BeadRange all{0, 1};
  IntegratorHistory h;  // Gear's higher derivatives (the state's, sim/sim_state.h)
  setForce(p, o);
  integ.start(p, h);
  std::map<int, PhasePoint> out;
  const int last = *std::max_element(periods.begin(), periods.end());
  for (long n = 1; n <= static_cast<long>(last) * stepsPerPeriod; ++n) {
    integ.predict(p, h, all);
    setForce(p, o);
    integ.correct(p, h, all);
    if (n % stepsPerPeriod == 0 && std::count(periods.begin(), periods.end(), n / stepsPerPeriod))
      out[static_cast<int>(n / stepsPerPeriod)] = {p.pos[0][0], p.vel[0][0]};
  }
  return out;
}

// Global error after `periods` periods at N, 2N, 4N steps per period, and the two slopes between them.
template <class Scheme>
std::vector<Real> globalErrorSlopes(const Oscillator& o, int n, int periods) {
  std::vector<Real> err;
  for (int k : {n, 2 * n, 4 * n}) {
    const PhasePoint got = integrate<Scheme>(o, k, {periods}).at(periods);
    // The exact solution at the time the integrator reached: periods * k steps of 1/k s.
    const PhasePoint exact = ExactFlow(periods * k * (1.0 / k), o.zeta).forward({o.x0, o.v0});
    err.push_back(phaseDistance(got, exact));
  }
  return {std::log2(err[0] / err[1]), std::log2(err[1] / err[2])};
}

// The error the scheme adds between periods 1 and 3, pulled back to t = 0 by the exact flow: an error
// made at the start (Gear's zero r3..r5) is carried along by the flow and cancels, so what is left is
// the scheme's own truncation error.
template <class Scheme>
std::vector<Real> accumulatedErrorSlopes(const Oscillator& o, int n) {
  std::vector<Real> err;
  for (int k : {n, 2 * n, 4 * n}) {
    const std::map<int, PhasePoint> got = integrate<Scheme>(o, k, {1, 3});
    const PhasePoint at1 = ExactFlow(k * (1.0 / k), o.zeta).backward(got.at(1));
    const PhasePoint at3 = ExactFlow(3 * k * (1.0 / k), o.zeta).backward(got.at(3));
    err.push_back(phaseDistance(at1, at3));
  }
  return {std::log2(err[0] / err[1]), std::log2(err[1] / err[2])};
}

// Velocity Verlet is second order (docs/MODEL.md §2.2). Start off a turning point, five periods. The error
// is C (w dt)^2 w t [1 + O((w dt)^2)]: at the coarsest 40 steps per period (w dt)^2 = 0.025 moves the
// slope by about log2(1.025) = 0.04 (measured: 2.00, 2.00), so 0.1.
TEST(Integrators, VerletGlobalErrorIsSecondOrder) {
  Oscillator o;
  o.x0 = 0.6 * kAmplitude;
  o.v0 = 0.8 * kAmplitude * kOmega;
  for (Real slope : globalErrorSlopes<VelocityVerlet>(o, 40, 5)) EXPECT_NEAR(slope, 2.0, 0.1);
}

// With a velocity-dependent force Verlet evaluates it at the half-step velocity v(t + dt/2) (as LAMMPS
// and LIGGGHTS do), which makes the damping first order (docs/MODEL.md §2.2). zeta = 0.1, one period;
// the next term is O(w dt) relative: 2 pi / 160 = 0.04 at the coarsest, so 0.1 (measured 1.02, 1.01).
TEST(Integrators, VerletWithDampingIsFirstOrder) {
  Oscillator o;
  o.zeta = 0.1;
  for (Real slope : globalErrorSlopes<VelocityVerlet>(o, 160, 1)) EXPECT_NEAR(slope, 1.0, 0.1);
}

// The 6-value Gear corrector for x'' = f has global order 5 (docs/MODEL.md §2.1: measured 5.0 with either
// c0). Its start-up, r2 = dt^2 F/(2m) and r3 = r4 = r5 = 0, is exact only for a polynomial of degree 2:
// a wrong scaled derivative r_k = dt^k x^(k)/k! shifts the trajectory by O(dt^k) for good (the error
// projects on the physical mode, which does not decay). So the global error at a fixed time from t = 0
// is set by the start-up, not by the corrector. Starting at rest at a turning point, the jerk is zero
// (r3 = 0 is exact) and x'''' = w^4 A, so r4 is wrong by (w dt)^4 A / 24 and the error is O(dt^4). (With
// a non-zero initial jerk, e.g. v0 != 0, the same start-up gives O(dt^2); in a run the beads start at
// rest under gravity, where r3 = 0 is exact.) At 160 steps per period the corrector's own error is
// below 2 % of the start-up's (measured), moving the slope by < 0.03 (measured 4.00, 4.00), so 0.1.
TEST(Integrators, Gear5GlobalErrorFromRestIsFourthOrder) {
  for (Real slope : globalErrorSlopes<Gear5>(Oscillator{}, 160, 1)) EXPECT_NEAR(slope, 4.0, 0.1);
}

// The corrector's own error, with the start-up error taken out (accumulatedErrorSlopes): order 5 with a
// velocity-dependent force (zeta = 0.1), where c0 = 3/20 is the value Gear gives for such forces. The
// next term is O(w dt) relative, 2 pi / 80 = 0.08 at the coarsest, so 0.15 (measured 5.08, 5.04).
// Undamped, the dt^5 term of c0 = 3/20 cancels and the order is 6 (measured 6.00, 6.00; with the
// undamped optimum c0 = 3/16 it would be 5.0): this pins the coefficient that run.json reports.
TEST(Integrators, Gear5CorrectorIsFifthOrder) {
  Oscillator damped;
  damped.zeta = 0.1;
  for (Real slope : accumulatedErrorSlopes<Gear5>(damped, 80)) EXPECT_NEAR(slope, 5.0, 0.15);
  for (Real slope : accumulatedErrorSlopes<Gear5>(Oscillator{}, 80)) EXPECT_NEAR(slope, 6.0, 0.15);
}

// Verlet is symplectic: on the linear oscillator it conserves H~ = v^2/2 + w^2 x^2 (1 - eps) / 2 with
// eps = (w dt)^2 / 4 exactly (expand one step). Started at rest at x = A, E = v^2/2 + w^2 x^2/2 is then
// H~ + eps w^2 x^2 / 2, and with x^2 <= 2 H~ / (w^2 (1 - eps)) = A^2 it stays within
// [E0 (1 - eps), E0] for ever: no drift. 1000 periods at 50 steps per period (eps = 3.9e-3); the band
// is widened by 1e-12 for rounding (5e4 steps of relative error ~1e-16), and its lower edge must be
// reached (the bead passes x ~ 0), so the test sees the band and not a looser bound.
TEST(Integrators, VerletEnergyStaysInItsBandOverManyPeriods) {
  const int stepsPerPeriod = 50, periods = 1000;
  const Real dt = 1.0 / stepsPerPeriod, eps = std::pow(kOmega * dt, 2) / 4;
  Particles p;
  p.add(0, 0, 3e-3, kMass, Vec3(kAmplitude, 0, 0));
  VelocityVerlet integ(IntegratorConfig{dt, true, false});
  const BeadRange all{0, 1};
  const Oscillator o;
  auto energy = [&] {
    return 0.5 * kMass * (std::pow(p.vel[0][0], 2) + std::pow(kOmega * p.pos[0][0], 2));
  };
  const Real e0 = energy();
  IntegratorHistory h;
  setForce(p, o);
  integ.start(p, h);
  Real lo = 1, hi = 1;
  for (long n = 0; n < static_cast<long>(periods) * stepsPerPeriod; ++n) {
    integ.predict(p, h, all);
    setForce(p, o);
    integ.correct(p, h, all);
    lo = std::min(lo, energy() / e0);
    hi = std::max(hi, energy() / e0);
  }
  EXPECT_GE(lo, 1 - eps - 1e-12);
  EXPECT_LE(hi, 1 + 1e-12);
  EXPECT_LT(lo, 1 - 0.99 * eps);
}

}  // namespace
}  // namespace saw
