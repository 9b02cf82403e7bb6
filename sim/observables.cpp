#include "sim/observables.h"

#include <cstdlib>
#include <limits>

namespace saw {

Real separationFactor(const HalfCounts& c) {
  const int total = c.leftHeavy + c.leftLight + c.rightHeavy + c.rightLight;
  if (total == 0) return std::numeric_limits<Real>::quiet_NaN();
  const int diff = std::abs(c.rightHeavy - c.rightLight) + std::abs(c.leftHeavy - c.leftLight);
  return 100.0 * diff / total;
}

HalfCounts countHalves(std::span<const Real> x, std::span<const int> species, int heavy, int light, Real xMid) {
  HalfCounts c;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool left = x[i] < xMid;
    if (species[i] == heavy) ++(left ? c.leftHeavy : c.rightHeavy);
    else if (species[i] == light) ++(left ? c.leftLight : c.rightLight);
  }
  return c;
}

Real centreOfMassDifference(std::span<const Real> x, std::span<const int> species, int heavy, int light) {
  Real sumH = 0, sumL = 0;
  int nH = 0, nL = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (species[i] == heavy) { sumH += x[i]; ++nH; }
    else if (species[i] == light) { sumL += x[i]; ++nL; }
  }
  if (nH == 0 || nL == 0) return std::numeric_limits<Real>::quiet_NaN();
  return sumL / nL - sumH / nH;
}

}  // namespace saw
