#include "app/interchange/stl_mesh.h"

#include <cstdio>

#include "sim/container_geometry.h"

namespace saw {
namespace {

// Two triangles of the rectangle a, b, c, d (counter-clockwise about n).
void addQuad(TriangleMesh& m, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  m.push_back({n, {a, b, c}});
  m.push_back({n, {a, c, d}});
}

// A wall face of the x-y outline, extruded from z = 0 to z = gap. The face runs a -> b with the cell on
// its left (normal n = tangent turned by +90 degrees); (gap z) x (b - a + gap z) = gap |b - a| n, so the
// order a, a + gap z, b + gap z, b is counter-clockwise about n.
void addExtruded(TriangleMesh& m, const WallFace& f, Real gap) {
  const Vec3 n(f.normal.x(), f.normal.y(), 0);
  const Vec3 a(f.a.x(), f.a.y(), 0), b(f.b.x(), f.b.y(), 0), gz(0, 0, gap);
  addQuad(m, n, a, a + gz, b + gz, b);
}

// The vertical panel at x filling the opening [lower, upper]; the cell lies at +x for the left wall.
void addGatePanel(TriangleMesh& m, Real x, Real lower, Real upper, Real gap, bool isLeft) {
  WallFace f;
  f.a = isLeft ? Vec2(x, upper) : Vec2(x, lower);
  f.b = isLeft ? Vec2(x, lower) : Vec2(x, upper);
  f.normal = Vec2(isLeft ? 1 : -1, 0);
  addExtruded(m, f, gap);
}

}  // namespace

ContainerMeshes containerMeshes(const Scene& scene) {
  const Container& c = scene.container;
  // The end walls as they are with both gates open: the panels fill the openings until the gates open.
  const ContainerGeometry g = buildGeometry(scene, true, true, 0);
  ContainerMeshes out;
  for (const WallFace& f : g.faces) {
    if (f.kind == WallKind::Base) addExtruded(out.base, f, c.gap);
    else if (f.kind == WallKind::EndWall) addExtruded(out.endWalls, f, c.gap);
    else if (f.kind == WallKind::Top) addExtruded(out.lid, f, c.gap);
  }
  if (c.left.enabled) addGatePanel(out.gateLeft, 0, g.leftLower, g.leftUpper, c.gap, true);
  if (c.right.enabled) addGatePanel(out.gateRight, g.length, g.rightLower, g.rightUpper, c.gap, false);
  // Plates over the whole end-wall-to-end-wall, base-to-lid rectangle.
  const Real L = g.length, H = c.height, G = c.gap;
  addQuad(out.plates, Vec3(0, 0, 1), Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(L, H, 0), Vec3(0, H, 0));
  addQuad(out.plates, Vec3(0, 0, -1), Vec3(0, 0, G), Vec3(0, H, G), Vec3(L, H, G), Vec3(L, 0, G));
  return out;
}

std::string stlAsciiText(const std::string& name, const TriangleMesh& mesh) {
  std::string s = "solid " + name + "\n";
  char buf[256];
  for (const StlTriangle& t : mesh) {
    std::snprintf(buf, sizeof buf, "  facet normal %.17g %.17g %.17g\n    outer loop\n", t.normal.x(), t.normal.y(),
                  t.normal.z());
    s += buf;
    for (const Vec3& p : t.v) {
      std::snprintf(buf, sizeof buf, "      vertex %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      s += buf;
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid " + name + "\n";
}

Real meshArea(const TriangleMesh& mesh) {
  Real a = 0;
  for (const StlTriangle& t : mesh) a += 0.5 * (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]).norm();
  return a;
}

}  // namespace saw
