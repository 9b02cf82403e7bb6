#include "sim/coarse_grain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace saw {
namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
constexpr Real kCutoff = 3;  // the kernel is cut at 3 standard deviations

// The grid nodes within 3 w of (x, y) and their normalised weights (sum of weights = 1 / c^2, so
// that sum of weight x c^2 = 1). Returns the count; nodes and weights are the caller's scratch.
// The nodes (i0..i1, j0..j1) of the grid inside the box [lowX, highX] x [lowY, highY].
struct NodeBox {
  int i0, i1, j0, j1;
};
NodeBox nodesIn(const FieldGrid& g, Real lowX, Real highX, Real lowY, Real highY) {
  return {std::max(0, static_cast<int>(std::floor(lowX / g.cell - 0.5))),
          std::min(g.nx - 1, static_cast<int>(std::ceil(highX / g.cell - 0.5))),
          std::max(0, static_cast<int>(std::floor(lowY / g.cell - 0.5))),
          std::min(g.ny - 1, static_cast<int>(std::ceil(highY / g.cell - 0.5)))};
}

// Scales weights of sum `sum` so that sum of weight x c^2 = 1; returns their count, 0 when none reached.
int normalised(const FieldGrid& g, Real sum, std::vector<int>& nodes, std::vector<Real>& weights) {
  if (!(sum > 0)) return 0;
  const Real norm = 1 / (sum * g.cell * g.cell);
  for (Real& wgt : weights) wgt *= norm;
  return static_cast<int>(nodes.size());
}

int kernelWeights(const FieldGrid& g, Real x, Real y, Real width, std::vector<int>& nodes, std::vector<Real>& weights) {
  nodes.clear();
  weights.clear();
  const Real reach = kCutoff * width, inv2w2 = 1 / (2 * width * width);
  const NodeBox b = nodesIn(g, x - reach, x + reach, y - reach, y + reach);
  Real sum = 0;
  for (int j = b.j0; j <= b.j1; ++j)
    for (int i = b.i0; i <= b.i1; ++i) {
      const Real dx = g.x(i) - x, dy = g.y(j) - y, r2 = dx * dx + dy * dy;
      if (r2 > reach * reach) continue;
      const Real wgt = std::exp(-r2 * inv2w2);
      nodes.push_back(j * g.nx + i);
      weights.push_back(wgt);
      sum += wgt;
    }
  // A bead farther than 3 w outside the grid reaches no node: its mass is not in the field.
  return normalised(g, sum, nodes, weights);
}

// The grid nodes within 3 w of the segment from (ax, ay) to (ax - bx, ay - by) and their weights, the
// Gaussian integrated along the segment, normalised as kernelWeights normalises a bead's. Along the
// segment's direction u (length L), a node at distance t along u from the start and p across it has
//   int_0^1 exp(-|r - a + s b|^2 / 2w^2) ds ~ exp(-p^2 / 2w^2) [erf(t / (sqrt2 w)) - erf((t - L) / (sqrt2 w))] / L
// up to a factor the normalisation removes. A segment much shorter than w is the point kernel.
int segmentWeights(const FieldGrid& g, Real ax, Real ay, Real bx, Real by, Real width, std::vector<int>& nodes,
                   std::vector<Real>& weights) {
  const Real length = std::hypot(bx, by);
  if (length < 1e-6 * width) return kernelWeights(g, ax, ay, width, nodes, weights);
  nodes.clear();
  weights.clear();
  const Real ux = -bx / length, uy = -by / length;
  const Real reach = kCutoff * width, inv2w2 = 1 / (2 * width * width), invSqrt2w = 1 / (std::numbers::sqrt2 * width);
  const NodeBox box = nodesIn(g, std::min(ax, ax - bx) - reach, std::max(ax, ax - bx) + reach,
                              std::min(ay, ay - by) - reach, std::max(ay, ay - by) + reach);
  Real sum = 0;
  for (int j = box.j0; j <= box.j1; ++j)
    for (int i = box.i0; i <= box.i1; ++i) {
      const Real dx = g.x(i) - ax, dy = g.y(j) - ay;
      const Real t = dx * ux + dy * uy, across2 = std::max<Real>(0, dx * dx + dy * dy - t * t);
      const Real along = t < 0 ? -t : t > length ? t - length : 0;  // beyond an end of the segment
      if (across2 + along * along > reach * reach) continue;
      const Real wgt = std::exp(-across2 * inv2w2) * (std::erf(t * invSqrt2w) - std::erf((t - length) * invSqrt2w));
      nodes.push_back(j * g.nx + i);
      weights.push_back(wgt);
      sum += wgt;
    }
  return normalised(g, sum, nodes, weights);
}

int groupOf(const FrameView& f, std::size_t i) {
  return f.species[i] == f.heavySpecies ? kHeavyBeads : f.species[i] == f.lightSpecies ? kLightBeads : -1;
}

std::vector<Real> quotient(const std::vector<Real>& a, const std::vector<Real>& b, Real scale = 1) {
  std::vector<Real> q(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) q[k] = b[k] > 0 ? scale * a[k] / b[k] : kNaN;
  return q;
}

}  // namespace

FieldGrid gridOver(Real length, Real height, Real cell) {
  FieldGrid g;
  g.cell = cell;
  g.nx = std::max(1, static_cast<int>(std::ceil(length / cell - 1e-9)));
  g.ny = std::max(1, static_cast<int>(std::ceil(height / cell - 1e-9)));
  return g;
}

void FieldSums::reset(const FieldGrid& g, Real gapWidth, bool planarModel) {
  grid = g;
  gap = gapWidth;
  planar = planarModel;
  frames = 0;
  const std::size_t n = g.nodes();
  for (int k = 0; k < kFieldGroups; ++k) {
    mass[k].assign(n, 0);
    volume[k].assign(n, 0);
    px[k].assign(n, 0);
    py[k].assign(n, 0);
  }
  for (std::vector<Real>* v : {&kxx, &kxy, &kyy, &kzz, &cxx, &cxy, &cyx, &cyy}) v->assign(n, 0);
  contactFrames = 0;
}

void FieldSums::add(const FieldSums& o) {
  frames += o.frames;
  auto addTo = [](std::vector<Real>& a, const std::vector<Real>& b) {
    for (std::size_t k = 0; k < a.size(); ++k) a[k] += b[k];
  };
  for (int g = 0; g < kFieldGroups; ++g) {
    addTo(mass[g], o.mass[g]);
    addTo(volume[g], o.volume[g]);
    addTo(px[g], o.px[g]);
    addTo(py[g], o.py[g]);
  }
  addTo(kxx, o.kxx);
  addTo(kxy, o.kxy);
  addTo(kyy, o.kyy);
  addTo(kzz, o.kzz);
  contactFrames += o.contactFrames;
  addTo(cxx, o.cxx);
  addTo(cxy, o.cxy);
  addTo(cyx, o.cyx);
  addTo(cyy, o.cyy);
}

void coarseGrain(const FrameView& f, Real width, FieldSums& out) {
  out.reset(out.grid, out.gap, f.planar);
  out.frames = 1;
  const FieldGrid& g = out.grid;
  std::vector<int> nodes;
  std::vector<Real> weights;
  const bool moving = f.vx.size() == f.x.size();
  // The contact stress, each contact once along its branch vector (in-plane components).
  if (f.contactsRecorded) {
    out.contactFrames = 1;
    for (const ContactRecord& c : f.contacts) {
      const int n = segmentWeights(g, c.centre.x(), c.centre.y(), c.branch.x(), c.branch.y(), width, nodes, weights);
      for (int k = 0; k < n; ++k) {
        const std::size_t node = static_cast<std::size_t>(nodes[k]);
        const Real w = weights[k];
        out.cxx[node] += c.force.x() * c.branch.x() * w;
        out.cxy[node] += c.force.x() * c.branch.y() * w;
        out.cyx[node] += c.force.y() * c.branch.x() * w;
        out.cyy[node] += c.force.y() * c.branch.y() * w;
      }
    }
  }
  // Pass 1: mass, volume and momentum per group.
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const int n = kernelWeights(g, f.x[i], f.y[i], width, nodes, weights);
    const int group = groupOf(f, i);
    const Real m = f.mass[i], v = 4.0 / 3.0 * std::numbers::pi * f.radius[i] * f.radius[i] * f.radius[i];
    const Real vx = moving ? f.vx[i] : 0, vy = moving ? f.vy[i] : 0;
    for (int k = 0; k < n; ++k) {
      const std::size_t node = static_cast<std::size_t>(nodes[k]);
      const Real w = weights[k];
      for (int grp : {static_cast<int>(kAllBeads), group}) {
        if (grp < 0) continue;
        out.mass[grp][node] += m * w;
        out.volume[grp][node] += v * w;
        out.px[grp][node] += m * vx * w;
        out.py[grp][node] += m * vy * w;
      }
    }
  }
  if (!moving) return;
  // Pass 2: the fluctuations about the velocity field at each node (kinetic stress).
  const std::vector<Real> vxField = quotient(out.px[kAllBeads], out.mass[kAllBeads]);
  const std::vector<Real> vyField = quotient(out.py[kAllBeads], out.mass[kAllBeads]);
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const int n = kernelWeights(g, f.x[i], f.y[i], width, nodes, weights);
    const Real m = f.mass[i], vz = f.vz.size() == f.x.size() ? f.vz[i] : 0;
    for (int k = 0; k < n; ++k) {
      const std::size_t node = static_cast<std::size_t>(nodes[k]);
      const Real w = m * weights[k];
      const Real dx = f.vx[i] - vxField[node], dy = f.vy[i] - vyField[node];
      out.kxx[node] += w * dx * dx;
      out.kxy[node] += w * dx * dy;
      out.kyy[node] += w * dy * dy;
      out.kzz[node] += w * vz * vz;  // the mean z velocity is zero by the plates' symmetry
    }
  }
}

Fields deriveFields(const FieldSums& s) {
  Fields f;
  f.grid = s.grid;
  const std::size_t n = s.grid.nodes();
  const Real perFrame = s.frames > 0 ? 1.0 / s.frames : kNaN, toVolume = perFrame / s.gap;
  auto scaled = [&](const std::vector<Real>& a) {
    std::vector<Real> r(n);
    for (std::size_t k = 0; k < n; ++k) r[k] = a[k] * toVolume;
    return r;
  };
  f.density = scaled(s.mass[kAllBeads]);
  for (int g = 0; g < kFieldGroups; ++g) {
    f.packingFraction[g] = scaled(s.volume[g]);
    f.vx[g] = quotient(s.px[g], s.mass[g]);
    f.vy[g] = quotient(s.py[g], s.mass[g]);
  }
  std::vector<Real> solids(n);
  for (std::size_t k = 0; k < n; ++k) solids[k] = s.volume[kHeavyBeads][k] + s.volume[kLightBeads][k];
  f.concentration = quotient(s.volume[kLightBeads], solids);
  std::vector<Real> trace(n);
  for (std::size_t k = 0; k < n; ++k) trace[k] = s.kxx[k] + s.kyy[k] + s.kzz[k];
  f.temperature = quotient(trace, s.mass[kAllBeads], 1.0 / (s.planar ? 2 : 3));
  f.stressXx = scaled(s.kxx);
  f.stressXy = scaled(s.kxy);
  f.stressYy = scaled(s.kyy);
  // The contact part over the frames that carried contacts; NaN where none did.
  const Real perContactFrame = s.contactFrames > 0 ? 1.0 / (s.contactFrames * s.gap) : kNaN;
  auto contact = [&](const std::vector<Real>& a) {
    std::vector<Real> r(n);
    for (std::size_t k = 0; k < n; ++k) r[k] = a[k] * perContactFrame;
    return r;
  };
  f.contactXx = contact(s.cxx);
  f.contactXy = contact(s.cxy);
  f.contactYx = contact(s.cyx);
  f.contactYy = contact(s.cyy);
  auto total = [&](const std::vector<Real>& kinetic, const std::vector<Real>& c) {
    std::vector<Real> r(n);
    for (std::size_t k = 0; k < n; ++k) r[k] = kinetic[k] + c[k];
    return r;
  };
  f.totalXx = total(f.stressXx, f.contactXx);
  f.totalXy = total(f.stressXy, f.contactXy);
  f.totalYx = total(f.stressXy, f.contactYx);
  f.totalYy = total(f.stressYy, f.contactYy);
  return f;
}

Real integratedMass(const FieldSums& s, FieldGroup g) {
  Real m = 0;
  for (Real v : s.mass[g]) m += v;
  return m * s.grid.cell * s.grid.cell / std::max(1, s.frames);
}

}  // namespace saw
