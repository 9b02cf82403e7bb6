#include "sim/container_geometry.h"

#include <algorithm>
#include <cmath>

namespace saw {
namespace {

// The profile of one period [0, L] for SteepLeft: rises over W to the apex, falls over L - W.
Real toothProfileSteepLeft(const Container& c, Real u) {
  const Real W = c.asymmetry * c.period;
  if (W > 0 && u < W) return c.toothHeight * u / W;
  return c.toothHeight * (c.period - u) / (c.period - W);
}

WallFace makeFace(Vec2 a, Vec2 b, WallKind kind) {
  WallFace f;
  f.a = a;
  f.b = b;
  const Vec2 d = b - a;
  f.length = d.norm();
  f.tangent = d / f.length;
  // The cell lies to the left of a -> b: normal = tangent rotated by +90 degrees.
  f.normal = Vec2(-f.tangent.y(), f.tangent.x());
  f.kind = kind;
  f.lo = a.cwiseMin(b);
  f.hi = a.cwiseMax(b);
  return f;
}

// An end wall from the base up to the top with an optional opening [lower, upper].
void addEndWall(ContainerGeometry& g, Real x, Real yBottom, Real top, bool open, Real lower, Real upper,
                bool isLeft) {
  // Left wall runs downward (normal +x), right wall upward (normal -x), so the cell is on the left.
  auto add = [&](Real y0, Real y1) {
    if (y1 - y0 <= 0) return;
    if (isLeft)
      g.faces.push_back(makeFace({x, y1}, {x, y0}, WallKind::EndWall));
    else
      g.faces.push_back(makeFace({x, y0}, {x, y1}, WallKind::EndWall));
  };
  if (!open) {
    add(yBottom, top);
    return;
  }
  add(yBottom, lower);
  add(upper, top);
  // The free ends of the wall at the opening are convex corners a bead can roll over.
  g.vertices.push_back({{x, lower}, WallKind::EndWall});
  g.vertices.push_back({{x, upper}, WallKind::EndWall});
}

}  // namespace

Real baseHeight(const Container& c, Real x) {
  const Real len = c.length();
  x = std::clamp(x, Real(0), len);
  if (c.orientation == ToothOrientation::SteepRight) x = len - x;
  Real u = std::fmod(x, c.period);
  if (u < 0) u += c.period;
  return toothProfileSteepLeft(c, u);
}

std::vector<Vec2> basePolyline(const Container& c) {
  const Real W = c.asymmetry * c.period;
  std::vector<Vec2> pts;
  for (int k = 0; k < c.teeth; ++k) {
    const Real x0 = k * c.period;
    pts.emplace_back(x0, 0);
    pts.emplace_back(x0 + W, c.toothHeight);
  }
  pts.emplace_back(c.length(), 0);
  if (c.orientation == ToothOrientation::SteepRight) {
    for (Vec2& p : pts) p.x() = c.length() - p.x();
    std::reverse(pts.begin(), pts.end());
  }
  return pts;
}

FaceDistance distanceToFace(const WallFace& f, const Vec2& p) {
  const Vec2 rel = p - f.a;
  const Real along = rel.dot(f.tangent);
  return {rel.dot(f.normal), along >= 0 && along <= f.length};
}

ContainerGeometry buildGeometry(const Scene& scene, bool leftOpen, bool rightOpen, Real reach) {
  const Container& c = scene.container;
  ContainerGeometry g;
  g.length = c.length();
  g.height = c.height;
  g.gap = c.gap;
  g.leftOpen = leftOpen;
  g.rightOpen = rightOpen;
  g.leftLower = c.left.lower;
  g.leftUpper = c.left.lower + c.left.opening;
  g.rightLower = c.right.lower;
  g.rightUpper = c.right.lower + c.right.opening;

  // Base: drop faces lying on an end wall (the vertical face of a kappa = 0 tooth at x = 0 or
  // x = length faces out of the cell), and start that end wall at the face's top instead.
  std::vector<Vec2> pts = basePolyline(c);
  Real leftBottom = pts.front().y(), rightBottom = pts.back().y();
  while (pts.size() > 2 && pts[0].x() == pts[1].x()) {
    pts.erase(pts.begin());
    leftBottom = pts.front().y();
  }
  while (pts.size() > 2 && pts[pts.size() - 1].x() == pts[pts.size() - 2].x()) {
    pts.pop_back();
    rightBottom = pts.back().y();
  }
  for (size_t i = 0; i + 1 < pts.size(); ++i) g.faces.push_back(makeFace(pts[i], pts[i + 1], WallKind::Base));
  // Convex corners of the base (apexes): the turn from one face to the next is clockwise.
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec2 d0 = pts[i] - pts[i - 1], d1 = pts[i + 1] - pts[i];
    if (d0.x() * d1.y() - d0.y() * d1.x() < 0) g.vertices.push_back({pts[i], WallKind::Base});
  }
  // Where the base meets an end wall the corner is concave (<= 180 degrees inside): no vertex.

  addEndWall(g, 0, leftBottom, c.height, leftOpen && c.left.enabled, g.leftLower, g.leftUpper, true);
  addEndWall(g, g.length, rightBottom, c.height, rightOpen && c.right.enabled, g.rightLower, g.rightUpper,
             false);
  g.faces.push_back(makeFace({g.length, c.height}, {0, c.height}, WallKind::Top));

  // Wall-free core: inside the end walls, below the top, above every base feature.
  g.coreXMin = 0;
  g.coreXMax = g.length;
  g.coreYMax = c.height;
  g.coreYMin = 0;
  for (const WallFace& f : g.faces)
    if (f.kind == WallKind::Base) g.coreYMin = std::max(g.coreYMin, f.hi.y());
  for (const WallVertex& v : g.vertices)
    if (v.kind == WallKind::Base) g.coreYMin = std::max(g.coreYMin, v.p.y());
  // Gate edges stick into the core only through the end walls, which the x-bounds already exclude.

  // Faces that end at each vertex (a bead inside a face's extent touches the face, not the corner).
  for (WallVertex& v : g.vertices) {
    int k = 0;
    for (int i = 0; i < static_cast<int>(g.faces.size()) && k < 2; ++i)
      if ((g.faces[i].a - v.p).norm() < 1e-12 || (g.faces[i].b - v.p).norm() < 1e-12) v.adjacent[k++] = i;
  }
  // Buckets over x, each listing the features whose x-extent, padded by reach, overlaps it.
  g.bucketWidth = std::max(c.period / 2, 2 * reach);
  const int nb = static_cast<int>(std::ceil(g.length / g.bucketWidth)) + 1;
  g.bucketFaces.assign(nb, {});
  g.bucketVertices.assign(nb, {});
  auto bucketRange = [&](Real x0, Real x1, auto&& fn) {
    const int b0 = std::clamp(static_cast<int>(std::floor((x0 - reach) / g.bucketWidth)), 0, nb - 1);
    const int b1 = std::clamp(static_cast<int>(std::floor((x1 + reach) / g.bucketWidth)), 0, nb - 1);
    for (int b = b0; b <= b1; ++b) fn(b);
  };
  for (int i = 0; i < static_cast<int>(g.faces.size()); ++i) {
    const WallFace& f = g.faces[i];
    bucketRange(std::min(f.a.x(), f.b.x()), std::max(f.a.x(), f.b.x()),
                [&](int b) { g.bucketFaces[b].push_back(i); });
  }
  for (int i = 0; i < static_cast<int>(g.vertices.size()); ++i) {
    const Vec2 p = g.vertices[i].p;
    bucketRange(p.x(), p.x(), [&](int b) { g.bucketVertices[b].push_back(i); });
  }
  return g;
}

ContainerOutline buildOutline(const Scene& scene, Real t) {
  const Container& c = scene.container;
  ContainerOutline o;
  o.base = basePolyline(c);
  o.length = c.length();
  o.height = c.height;
  o.gap = c.gap;
  o.wallThickness = 0.5 * (scene.species.empty() ? 6e-3 : scene.species[0].diameter);
  o.gates.push_back({true, c.left.lower, c.left.lower + c.left.opening, c.left.enabled && t >= c.left.openTime});
  o.gates.push_back(
      {false, c.right.lower, c.right.lower + c.right.opening, c.right.enabled && t >= c.right.openTime});
  o.inletEnabled = scene.inlet.enabled;
  const Real dmax = scene.species.empty() ? 6e-3 : scene.species[0].diameter;
  o.inlet = {scene.inlet.x < 0 ? o.length / 2 : scene.inlet.x, scene.inlet.y < 0 ? c.height - 2 * dmax : scene.inlet.y};
  return o;
}

}  // namespace saw
