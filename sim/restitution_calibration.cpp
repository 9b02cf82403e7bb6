#include "sim/restitution_calibration.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

namespace saw {
namespace {

Real dampingProfile(CollisionLaw law, Real xi) {
  switch (law) {
    case CollisionLaw::SqrtDelta: return std::sqrt(xi);
    case CollisionLaw::Tsuji: return std::sqrt(std::sqrt(xi));
    case CollisionLaw::Linear: return 1;
  }
  return 1;
}

Real elastic(CollisionLaw law, Real xi) { return law == CollisionLaw::Linear ? xi : xi * std::sqrt(xi); }

}  // namespace

CollisionOutcome simulateUnitCollision(CollisionLaw law, Real beta, bool clampAttractive) {
  // RK4 on (xi, xi'). The step is 1/20000 of the elastic contact time: the onset singularity of
  // xi^0.5 and xi^0.25 limits RK4 to about first order there, which still leaves |de| < 1e-6.
  const Real h = (law == CollisionLaw::Linear ? kPi : kHertzUnitContactTime) / 20000;
  auto accel = [&](Real xi, Real v) {
    const Real x = std::max(xi, Real(0));
    Real f = elastic(law, x) + beta * dampingProfile(law, x) * v;
    if (clampAttractive) f = std::max(f, Real(0));
    return -f;
  };
  Real xi = 0, v = 1, tau = 0, maxXi = 0;
  for (int it = 0; it < 10'000'000; ++it) {
    const Real k1x = v, k1v = accel(xi, v);
    const Real k2x = v + 0.5 * h * k1v, k2v = accel(xi + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const Real k3x = v + 0.5 * h * k2v, k3v = accel(xi + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const Real k4x = v + h * k3v, k4v = accel(xi + h * k3x, v + h * k3v);
    const Real xiNew = xi + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const Real vNew = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xiNew <= 0 && tau > 0) {
      // End of contact between the two steps: interpolate linearly to xi = 0.
      const Real s = xi / (xi - xiNew);
      return {-(v + s * (vNew - v)), tau + s * h, maxXi};
    }
    xi = xiNew;
    v = vNew;
    tau += h;
    maxXi = std::max(maxXi, xi);
    // A clamped, heavily damped contact can stop inside the overlap (no rebound): e -> 0.
    if (v > -1e-12 && v < 1e-12 && xi > 0 && tau > 100) return {0, tau, maxXi};
  }
  return {0, tau, maxXi};
}

Real calibrateBeta(CollisionLaw law, Real e, bool clampAttractive) {
  if (e >= 1) return 0;
  // A pure function of its arguments that costs ~0.1 s: remember results (sweeps and tests build many
  // worlds with the same few restitution coefficients).
  static std::mutex mutex;
  static std::map<std::tuple<int, Real, bool>, Real> cache;
  const auto key = std::make_tuple(static_cast<int>(law), e, clampAttractive);
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  Real lo = 0, hi = 0.5;
  while (simulateUnitCollision(law, hi, clampAttractive).restitution > e && hi < 1e3) hi *= 2;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    if (simulateUnitCollision(law, mid, clampAttractive).restitution > e)
      lo = mid;
    else
      hi = mid;
  }
  const Real beta = 0.5 * (lo + hi);
  std::lock_guard<std::mutex> lock(mutex);
  cache.emplace(key, beta);
  return beta;
}

Real tsujiAlpha(Real e) {
  const Real l = std::log(e);
  return std::sqrt(5.0) * std::abs(l) / std::sqrt(l * l + kPi * kPi);
}

}  // namespace saw
