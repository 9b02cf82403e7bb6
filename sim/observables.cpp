#include "sim/observables.h"

#include <cstdlib>
#include <limits>

namespace saw {

HeavyLight heavyAndLightSpecies(std::span<const Real> densities) {
  const int n = static_cast<int>(densities.size());
  int densest = 0, lightest = 0;
  for (int i = 1; i < n; ++i) {
    if (densities[i] > densities[densest]) densest = i;
    if (densities[i] < densities[lightest]) lightest = i;
  }
  // Both must be one species each: a tie for the densest or the least dense leaves them undefined.
  int atMax = 0, atMin = 0;
  for (int i = 0; i < n; ++i) {
    atMax += densities[i] == densities[densest];
    atMin += densities[i] == densities[lightest];
  }
  if (n < 2 || atMax > 1 || atMin > 1) return {};
  return {densest, lightest};
}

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

Real separationFactor(const int counts[2][2]) {
  return separationFactor({counts[0][0], counts[0][1], counts[1][0], counts[1][1]});
}

void sampleBed(Sample& s, std::span<const Real> x, std::span<const int> species, int heavy, int light, Real xMid) {
  const HalfCounts hc = countHalves(x, species, heavy, light, xMid);
  s.nLeftHeavy = hc.leftHeavy;
  s.nLeftLight = hc.leftLight;
  s.nRightHeavy = hc.rightHeavy;
  s.nRightLight = hc.rightLight;
  if (light < 0) return;
  s.q = separationFactor(hc);
  s.dxCm = centreOfMassDifference(x, species, heavy, light);
}

}  // namespace saw
