#include "app/interchange/stl_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "sim/container_geometry.h"

namespace saw {
namespace {

// The point i/n of the way from a to b; b itself at i = n, so that neighbouring strips share their
// vertices bit for bit.
Vec3 along(const Vec3& a, const Vec3& b, int i, int n) { return i == n ? b : Vec3(a + (b - a) * (Real(i) / n)); }

// The rectangle swept by the segment p0 -> p1 moved by `across`, as an n x m grid of cells (n along the
// segment, m across), two triangles each, counter-clockwise about normal. `across` has a zero component
// wherever the segment may not (it is along z for the extruded faces, along y for the plates), so
// P(i) + Q(j) adds exactly and the grid's border lies on the rectangle's.
void addGrid(TriangleMesh& mesh, const Vec3& normal, const Vec3& p0, const Vec3& p1, const Vec3& across, int n, int m) {
  const bool ccw = (p1 - p0).cross(across).dot(normal) > 0;
  const Vec3 zero(0, 0, 0);
  auto p = [&](int i, int j) { return Vec3(along(p0, p1, i, n) + along(zero, across, j, m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const Vec3 a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), d = p(i, j + 1);
      if (ccw) {
        mesh.push_back({normal, {a, b, c}});
        mesh.push_back({normal, {a, c, d}});
      } else {
        mesh.push_back({normal, {a, c, b}});
        mesh.push_back({normal, {a, d, c}});
      }
    }
}

constexpr int kMaxCellsAcross = 64;

// Cells of at most `width` along a segment of the given length: between width / 2 and width long.
int cellsAlong(Real length, Real width) { return std::max(1, static_cast<int>(std::ceil(length / width - 1e-9))); }

// A chain of rectangles that share the edge `across` (the faces of the x-y outline extruded over the gap,
// or one plate): one cell count across for all, so that neighbouring faces meet vertex to vertex, with
// cells no wider than the shortest face; along each face cells between half and the whole of that width.
// Every cell then has sides in a ratio below 2, so every triangle's smallest angle exceeds atan(1/2).
void addStrip(TriangleMesh& mesh, const std::vector<std::pair<Vec3, Vec3>>& segments, const std::vector<Vec3>& normals,
              const Vec3& across) {
  if (segments.empty()) return;
  const Real width = across.norm();
  // (A face far shorter than the gap would ask for thousands of cells across: at most kMaxCellsAcross,
  // and the quality check of the export names what is left.)
  int m = 1;
  for (const auto& [a, b] : segments)
    if ((b - a).norm() > 0) m = std::max(m, std::min(kMaxCellsAcross, cellsAlong(width, (b - a).norm())));
  const Real cell = width / m;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& [a, b] = segments[k];
    if ((b - a).norm() <= 0) continue;
    addGrid(mesh, normals[k], a, b, across, cellsAlong((b - a).norm(), cell), m);
  }
}

// The wall faces of one kind, extruded from z = 0 to z = gap, normals into the cell.
void addExtruded(TriangleMesh& mesh, const std::vector<WallFace>& faces, Real gap) {
  std::vector<std::pair<Vec3, Vec3>> segments;
  std::vector<Vec3> normals;
  for (const WallFace& f : faces) {
    segments.emplace_back(Vec3(f.a.x(), f.a.y(), 0), Vec3(f.b.x(), f.b.y(), 0));
    normals.emplace_back(f.normal.x(), f.normal.y(), 0);
  }
  addStrip(mesh, segments, normals, Vec3(0, 0, gap));
}

std::vector<WallFace> facesOf(const ContainerGeometry& g, WallKind kind) {
  std::vector<WallFace> out;
  for (const WallFace& f : g.faces)
    if (f.kind == kind) out.push_back(f);
  return out;
}

// The vertical panel at x filling the opening [lower, upper]; the cell lies at +x for the left wall.
void addGatePanel(TriangleMesh& m, Real x, Real lower, Real upper, Real gap, bool isLeft) {
  addStrip(m, {{Vec3(x, lower, 0), Vec3(x, upper, 0)}}, {Vec3(isLeft ? 1 : -1, 0, 0)}, Vec3(0, 0, gap));
}

}  // namespace

ContainerMeshes containerMeshes(const Scene& scene) {
  const Container& c = scene.container;
  // The end walls as they are with both gates open: the panels fill the openings until the gates open.
  const ContainerGeometry g = buildGeometry(scene, true, true, 0);
  ContainerMeshes out;
  addExtruded(out.base, facesOf(g, WallKind::Base), c.gap);
  addExtruded(out.endWalls, facesOf(g, WallKind::EndWall), c.gap);
  addExtruded(out.lid, facesOf(g, WallKind::Top), c.gap);
  if (c.left.enabled) addGatePanel(out.gateLeft, 0, g.leftLower, g.leftUpper, c.gap, true);
  if (c.right.enabled) addGatePanel(out.gateRight, g.length, g.rightLower, g.rightUpper, c.gap, false);
  // Plates over the whole end-wall-to-end-wall, base-to-lid rectangle.
  const Real L = g.length, H = c.height, G = c.gap;
  addStrip(out.plates, {{Vec3(0, 0, 0), Vec3(L, 0, 0)}}, {Vec3(0, 0, 1)}, Vec3(0, H, 0));
  addStrip(out.plates, {{Vec3(0, 0, G), Vec3(L, 0, G)}}, {Vec3(0, 0, -1)}, Vec3(0, H, 0));
  return out;
}

MeshQuality meshQuality(const TriangleMesh& mesh) {
  MeshQuality q;
  q.triangles = mesh.size();
  if (mesh.empty()) return q;
  q.minAngleDeg = 180;
  q.maxEdgeRatio = 1;
  for (const StlTriangle& t : mesh) {
    Real shortest = INFINITY, longest = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = t.v[(k + 1) % 3] - t.v[k], e2 = t.v[(k + 2) % 3] - t.v[k];
      // The angle at vertex k from atan2(|e1 x e2|, e1 . e2): accurate for slivers, where acos is not.
      q.minAngleDeg = std::min(q.minAngleDeg, std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180 / kPi);
      shortest = std::min(shortest, e1.norm());
      longest = std::max(longest, e1.norm());
    }
    q.maxEdgeRatio = std::max(q.maxEdgeRatio, longest / shortest);
  }
  return q;
}

MeshQuality meshQuality(const ContainerMeshes& m) {
  MeshQuality all;
  all.minAngleDeg = 180;
  all.maxEdgeRatio = 1;
  for (const TriangleMesh* mesh : {&m.base, &m.endWalls, &m.gateLeft, &m.gateRight, &m.plates, &m.lid}) {
    if (mesh->empty()) continue;
    const MeshQuality q = meshQuality(*mesh);
    all.triangles += q.triangles;
    all.minAngleDeg = std::min(all.minAngleDeg, q.minAngleDeg);
    all.maxEdgeRatio = std::max(all.maxEdgeRatio, q.maxEdgeRatio);
  }
  return all;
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
