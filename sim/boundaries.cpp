#include "sim/boundaries.h"

#include <algorithm>

namespace saw {

void Boundaries::configure(const Scene& scene) {
  const int n = static_cast<int>(scene.species.size());
  int total = 0;
  for (const Species& s : scene.species) total += s.count;
  speciesFraction_.clear();
  for (const Species& s : scene.species) speciesFraction_.push_back(total > 0 ? Real(s.count) / total : 1.0 / n);
}

bool Boundaries::updateGates(const Container& c, Real time) {
  // Gates open at their times: the end walls get an opening with two convex edges.
  const bool lo = c.left.enabled && time >= c.left.openTime, ro = c.right.enabled && time >= c.right.openTime;
  if (lo == leftOpen_ && ro == rightOpen_) return false;
  leftOpen_ = lo;
  rightOpen_ = ro;
  return true;
}

Crossing Boundaries::crossing(const ContainerGeometry& g, Real x, Real y) const {
  // A bead leaves through an open gate when its centre crosses the end wall's plane inside the opening
  // (it is then half out and moving out; the end wall no longer acts on it). A centre crossing the plane
  // anywhere else has tunnelled through a wall.
  const bool outLeft = x < 0, outRight = x > g.length;
  if (!outLeft && !outRight) return Crossing::BaseOrTop;
  const bool open = outLeft ? leftOpen_ : rightOpen_;
  const Real lower = outLeft ? g.leftLower : g.rightLower;
  const Real upper = outLeft ? g.leftUpper : g.rightUpper;
  return open && y > lower && y < upper ? Crossing::Exit : Crossing::ClosedWall;
}

void Boundaries::recordExit(ExitRecord& r, int side, int sp, int heavy, int light, Real time) {
  if (sp == heavy || sp == light) {
    const int kind = sp == heavy ? 0 : 1;
    ++r.counts.exited[side][kind];
    r.times[side][kind].push_back(time);
  } else {
    ++r.counts.exitedOther;
  }
  ++r.counts.pending;
}

Boundaries::Insertion Boundaries::nextInsertion(const Scene& scene, const ContainerOutline& outline,
                                                std::mt19937_64& rng) const {
  // A random species by the inlet probabilities, then a jittered x at the inlet point.
  const Container& c = scene.container;
  std::uniform_real_distribution<Real> u01(0, 1);
  const Real pick = u01(rng);
  int sp = 0;
  for (Real acc = 0; sp < static_cast<int>(speciesFraction_.size()) - 1; ++sp) {
    acc += speciesFraction_[sp];
    if (pick < acc) break;
  }
  const Real r = scene.species[sp].diameter / 2;
  const Real x0 = outline.inlet.x(), y0 = outline.inlet.y();
  std::uniform_real_distribution<Real> jit(-scene.inlet.jitter, scene.inlet.jitter);
  const Real x = std::clamp(x0 + jit(rng), r, c.length() - r), y = std::min(y0, c.height - r);
  if (!layeredCell(scene)) return {sp, Vec3(x, y, c.gap / 2)};
  // A layered cell's inlet spans its width: z uniform over the gap, clear of the plates.
  std::uniform_real_distribution<Real> across(r, c.gap - r);
  return {sp, Vec3(x, y, across(rng))};
}

bool Boundaries::roomFor(const Particles& p, const Vec3& pos, Real r) {
  for (std::size_t j = 0; j < p.size(); ++j) {
    const Vec3 d(p.pos[0][j] - pos.x(), p.pos[1][j] - pos.y(), p.pos[2][j] - pos.z());
    const Real minDist = 1.02 * (r + p.radius[j]);
    if (d.squaredNorm() < minDist * minDist) return false;
  }
  return true;
}

void Boundaries::exitsSince(const ExitRecord& r, Real since, int out[2][2]) {
  for (int side = 0; side < 2; ++side)
    for (int kind = 0; kind < 2; ++kind) {
      const auto& v = r.times[side][kind];
      out[side][kind] = static_cast<int>(v.end() - std::lower_bound(v.begin(), v.end(), since));
    }
}

}  // namespace saw
