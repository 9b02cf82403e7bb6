// The prescribed container motion X(t) = -x0 cos(omega t), V = x0 omega sin(omega t),
// A = x0 omega^2 cos(omega t), omega = 2 pi f (docs/MODEL.md §1.8). Analytic: never integrated, so it has no
// secular drift. Before t = 0 (settling) the container rests at X = -x0, continuous with t = 0.
#pragma once

#include <cmath>

#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

struct DriveState {
  Vec3 displacement{0, 0, 0};  // container offset in the lab frame [m]
  Vec3 velocity{0, 0, 0};      // [m/s]
  Vec3 acceleration{0, 0, 0};  // [m/s^2]
};

inline DriveState driveAt(const Drive& d, Real t) {
  const Real w = 2 * kPi * d.frequency;
  const Real x0 = d.amplitude;
  const int axis = d.direction == DriveDirection::Horizontal ? 0 : 1;
  DriveState s;
  if (t <= 0) {
    s.displacement[axis] = -x0;
    return s;
  }
  const Real c = std::cos(w * t), sn = std::sin(w * t);
  s.displacement[axis] = -x0 * c;
  s.velocity[axis] = x0 * w * sn;
  s.acceleration[axis] = x0 * w * w * c;
  return s;
}

// The acceleration the drive switches on with at t = 0, A(0+) = x0 omega^2 along its axis; driveAt(0)
// gives the resting container's A(0-) = 0. The integrators restart from A(0+) (World::step).
inline Vec3 driveStartAcceleration(const Drive& d) {
  const Real w = 2 * kPi * d.frequency;
  Vec3 a(0, 0, 0);
  a[d.direction == DriveDirection::Horizontal ? 0 : 1] = d.amplitude * w * w;
  return a;
}

// Peak speed x0 omega and dimensionless acceleration Gamma = x0 omega^2 / g.
inline Real drivePeakSpeed(const Drive& d) { return d.amplitude * 2 * kPi * d.frequency; }
inline Real driveGamma(const Drive& d, Real g) {
  const Real w = 2 * kPi * d.frequency;
  return g > 0 ? d.amplitude * w * w / g : std::numeric_limits<Real>::infinity();
}

}  // namespace saw
