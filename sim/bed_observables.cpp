#include "sim/bed_observables.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace saw {
namespace {

Real sphereVolume(Real r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Height of the base polyline at x (linear between its vertices, clamped at its ends).
Real baseHeightAt(const std::vector<Vec2>& base, Real x) {
  if (base.empty()) return 0;
  if (x <= base.front().x()) return base.front().y();
  for (std::size_t k = 1; k < base.size(); ++k) {
    const Vec2& a = base[k - 1];
    const Vec2& b = base[k];
    if (x <= b.x()) return b.x() > a.x() ? a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()) : b.y();
  }
  return base.back().y();
}

// The mean of the base height over [a, b], by the midpoint rule on 16 points (a tooth is wider than a
// bead, so a column of two diameters holds at most one vertex: the error is below 1 % of its rise).
Real meanBaseHeight(const std::vector<Vec2>& base, Real a, Real b) {
  constexpr int kPoints = 16;
  Real sum = 0;
  for (int k = 0; k < kPoints; ++k) sum += baseHeightAt(base, a + (b - a) * (k + 0.5) / kPoints);
  return sum / kPoints;
}

}  // namespace

Real signedSeparationFactor(const HalfCounts& c) {
  const int total = c.leftHeavy + c.leftLight + c.rightHeavy + c.rightLight;
  if (total == 0) return Sample::kNaN;
  const int excess = (c.rightLight - c.rightHeavy) - (c.leftLight - c.leftHeavy);
  return 100.0 * excess / total;
}

LaceyIndex laceyMixingIndex(std::span<const Real> x, std::span<const Real> y, std::span<const int> species,
                            int heavy, int light, Real cell) {
  LaceyIndex out;
  if (light < 0 || !(cell > 0) || x.empty()) return out;
  // The grid spans the beads' bounding box, anchored at the container frame's origin.
  Real xMax = 0, yMax = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xMax = std::max(xMax, x[i]);
    yMax = std::max(yMax, y[i]);
  }
  const long nx = static_cast<long>(xMax / cell) + 1, ny = static_cast<long>(yMax / cell) + 1;
  std::vector<int> total(static_cast<std::size_t>(nx * ny), 0), lights(total.size(), 0);
  int n = 0, nLight = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (species[i] != heavy && species[i] != light) continue;
    const long cx = std::clamp(static_cast<long>(x[i] / cell), 0L, nx - 1);
    const long cy = std::clamp(static_cast<long>(y[i] / cell), 0L, ny - 1);
    const std::size_t k = static_cast<std::size_t>(cy * nx + cx);
    ++total[k];
    ++n;
    if (species[i] == light) ++lights[k], ++nLight;
  }
  if (n == 0 || nLight == 0 || nLight == n) return out;
  const Real p = static_cast<Real>(nLight) / n;
  // sigma^2 weighted by beads per cell (Lacey 1954; Fan et al. 1970 for the weighting).
  Real sum = 0;
  int occupied = 0;
  for (std::size_t k = 0; k < total.size(); ++k) {
    if (total[k] == 0) continue;
    ++occupied;
    const Real d = static_cast<Real>(lights[k]) / total[k] - p;
    sum += total[k] * d * d;
  }
  const Real sigma2 = sum / n;
  const Real beadsPerCell = static_cast<Real>(n) / occupied;
  out.beadsPerCell = beadsPerCell;
  if (!(beadsPerCell > 1)) return out;
  const Real s0 = p * (1 - p), sr = s0 / beadsPerCell;
  out.m = (s0 - sigma2) / (s0 - sr);
  return out;
}

SpeciesMotion speciesMotion(const FrameView& f, int species) {
  SpeciesMotion m;
  if (species < 0) return m;
  const std::size_t n = f.species.size();
  const bool hasVelocity = f.vx.size() == n && f.vy.size() == n && f.vz.size() == n;
  const bool hasSpin = f.wx.size() == n && f.wy.size() == n && f.wz.size() == n && f.radius.size() == n;
  // First pass: means (the temperature is the spread about them, so a second pass keeps it exact
  // for a rigid translation instead of cancelling <v^2> - <v>^2).
  Real sy = 0, sv[3] = {0, 0, 0}, sw[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    if (f.species[i] != species) continue;
    ++m.count;
    sy += f.y[i];
    if (hasVelocity) sv[0] += f.vx[i], sv[1] += f.vy[i], sv[2] += f.vz[i];
    if (hasSpin) sw[0] += f.wx[i], sw[1] += f.wy[i], sw[2] += f.wz[i];
  }
  if (m.count == 0) return m;
  const Real inv = 1.0 / m.count;
  m.yMean = sy * inv;
  if (!hasVelocity) return m;
  const Real v[3] = {sv[0] * inv, sv[1] * inv, sv[2] * inv};
  const Real w[3] = {sw[0] * inv, sw[1] * inv, sw[2] * inv};
  m.vx = v[0];
  m.vy = v[1];
  Real tv = 0, tw = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (f.species[i] != species) continue;
    const Real dv[3] = {f.vx[i] - v[0], f.vy[i] - v[1], f.vz[i] - v[2]};
    tv += dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2];
    if (hasSpin) {
      const Real dw[3] = {f.wx[i] - w[0], f.wy[i] - w[1], f.wz[i] - w[2]};
      tw += 0.4 * f.radius[i] * f.radius[i] * (dw[0] * dw[0] + dw[1] * dw[1] + dw[2] * dw[2]);
    }
  }
  const Real dimT = f.planar ? 2 : 3, dimR = f.planar ? 1 : 3;
  m.temperature = tv * inv / dimT;
  if (hasSpin) m.rotationalTemperature = tw * inv / dimR;
  return m;
}

Real meanDiameter(const FrameView& f) {
  if (f.radius.empty()) return Sample::kNaN;
  Real s = 0;
  for (Real r : f.radius) s += 2 * r;
  return s / static_cast<Real>(f.radius.size());
}

BedProfile bedProfile(const FrameView& f, Real column) {
  BedProfile b;
  if (!f.outline || f.x.empty() || !(column > 0) || !(f.outline->length > 0)) return b;
  const ContainerOutline& o = *f.outline;
  const long nCols = std::max(1L, static_cast<long>(std::ceil(o.length / column)));
  const Real width = o.length / static_cast<Real>(nCols);
  std::vector<Real> top(static_cast<std::size_t>(nCols), -1);
  Real volume = 0, volumeHeavy = 0, volumeLight = 0;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const long c = std::clamp(static_cast<long>(f.x[i] / width), 0L, nCols - 1);
    Real& t = top[static_cast<std::size_t>(c)];
    t = std::max(t, f.y[i] + f.radius[i]);
    const Real v = sphereVolume(f.radius[i]);
    volume += v;
    if (f.species[i] == f.heavySpecies) volumeHeavy += v;
    else if (f.species[i] == f.lightSpecies) volumeLight += v;
  }
  // Column by column: the bed between the base and the column's top.
  Real area = 0, topSum = 0;
  int occupied = 0;
  for (long c = 0; c < nCols; ++c) {
    const Real t = top[static_cast<std::size_t>(c)];
    if (t < 0) continue;
    ++occupied;
    topSum += t;
    const Real floor = meanBaseHeight(o.base, c * width, (c + 1) * width);
    area += width * std::max<Real>(0, t - floor);
  }
  b.height = topSum / occupied;
  const Real bedVolume = area * o.gap;
  if (!(bedVolume > 0)) return b;
  b.packingFraction = volume / bedVolume;
  if (f.heavySpecies >= 0) b.packingFractionHeavy = volumeHeavy / bedVolume;
  if (f.lightSpecies >= 0) b.packingFractionLight = volumeLight / bedVolume;
  return b;
}

void sampleBedState(Sample& s, const FrameView& f, Real mixingCell) {
  const int heavy = f.heavySpecies, light = f.lightSpecies;
  const HalfCounts hc{s.nLeftHeavy, s.nLeftLight, s.nRightHeavy, s.nRightLight};
  const SpeciesMotion mh = speciesMotion(f, heavy), ml = speciesMotion(f, light);
  s.yCmHeavy = mh.yMean;
  s.vxHeavy = mh.vx;
  s.vyHeavy = mh.vy;
  s.temperatureHeavy = mh.temperature;
  s.rotTemperatureHeavy = mh.rotationalTemperature;
  const BedProfile bed = bedProfile(f, 2 * meanDiameter(f));
  s.bedHeight = bed.height;
  s.packingFractionBed = bed.packingFraction;
  s.packingFractionHeavy = bed.packingFractionHeavy;
  if (light < 0) return;
  s.qSigned = signedSeparationFactor(hc);
  s.yCmLight = ml.yMean;
  s.dyCm = ml.count > 0 && mh.count > 0 ? ml.yMean - mh.yMean : Sample::kNaN;
  s.vxLight = ml.vx;
  s.vyLight = ml.vy;
  s.temperatureLight = ml.temperature;
  s.rotTemperatureLight = ml.rotationalTemperature;
  s.packingFractionLight = bed.packingFractionLight;
  const LaceyIndex lacey = laceyMixingIndex(f.x, f.y, f.species, heavy, light, mixingCell);
  s.laceyM = lacey.m;
  s.laceyBeadsPerCell = lacey.beadsPerCell;
}

}  // namespace saw
