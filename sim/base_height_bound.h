// An upper bound of the sawtooth's base height without a library call, for the per-step test whether a
// bead may have left the cell (World::monitorBlock).
#pragma once

#include <cmath>

#include "sim/container_geometry.h"

namespace saw {

// A bound the base height baseHeight(c, x) never exceeds, for x in [0, length], without its library call
// to fmod: the monitors use it to decide whether boundaries() must look at a chunk, and boundaries()
// decides with the exact test. The period's start is found by multiplying with 1/L, which may land an ulp
// on the wrong side of a period's end; within a nanometre of one the bound is the apex height (the
// steep face of kappa = 0 stands there), elsewhere the profile plus a picometre for rounding.
struct BaseHeightBound {
  Real length, period, invPeriod, rise, invRise, invFall, apex;
  bool flip;
  explicit BaseHeightBound(const Container& c)
      : length(c.length()), period(c.period), invPeriod(1 / c.period), rise(c.asymmetry * c.period),
        invRise(rise > 0 ? 1 / rise : 0), invFall(1 / (c.period - rise)), apex(c.toothHeight),
        flip(c.orientation == ToothOrientation::SteepRight) {}
  Real operator()(Real x) const {
    if (flip) x = length - x;
    Real u = x - std::floor(x * invPeriod) * period;
    if (u < 0) u += period;
    if (u >= period) u -= period;
    if (u < 1e-9 || u > period - 1e-9) return apex;
    return (u < rise ? apex * u * invRise : apex * (period - u) * invFall) + 1e-12;
  }
};

}  // namespace saw
