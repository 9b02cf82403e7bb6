// The container meshes of the LIGGGHTS export (app/interchange/stl_mesh.h) against closed forms: the base
// area is the sawtooth profile's length times the gap, the end walls and gate panels cover the walls
// exactly, every triangle's winding agrees with its normal and the normal points into the cell. And the
// drive of the deck (app/interchange/liggghts_deck.h): the walls move by X(t) - X(0) of sim/drive.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "app/interchange/liggghts_deck.h"
#include "app/interchange/stl_mesh.h"
#include "sim/container_geometry.h"
#include "sim/drive.h"

namespace saw {
namespace {

Scene sixTeeth(Real asymmetry) {
  Scene s = paperDefaultScene();
  s.container.teeth = 6;
  s.container.asymmetry = asymmetry;
  s.container.height = 0.12;
  return s;
}

// Rounding of a few dozen products of centimetre lengths: far below 1e-12 m^2.
constexpr Real kAreaTol = 1e-12;

TEST(LiggghtsMesh, BaseAreaIsTheProfileLengthTimesTheGap) {
  for (Real kappa : {0.0, 0.25, 0.5}) {
    SCOPED_TRACE(kappa);
    const Scene s = sixTeeth(kappa);
    const Container& c = s.container;
    const Real W = kappa * c.period;
    // Each tooth rises over W and falls over L - W; at kappa = 0 the rise is the vertical face of height h,
    // and the one that lies on an end wall belongs to that wall.
    const Real rise = W > 0 ? std::hypot(W, c.toothHeight) : c.toothHeight;
    const Real fall = std::hypot(c.period - W, c.toothHeight);
    const Real length = c.teeth * (rise + fall) - (W > 0 ? 0 : c.toothHeight);
    EXPECT_NEAR(meshArea(containerMeshes(s).base), length * c.gap, kAreaTol);
  }
}

TEST(LiggghtsMesh, EndWallsAndGatePanelsCoverBothWalls) {
  const Scene s = sixTeeth(0);
  const Container& c = s.container;
  const ContainerMeshes m = containerMeshes(s);
  // kappa = 0, steep right: the left wall starts at the valley (y = 0), the right one at the apex (y = h),
  // whose vertical tooth face is part of that wall.
  const Real wallHeights = c.height + (c.height - c.toothHeight);
  EXPECT_NEAR(meshArea(m.endWalls) + meshArea(m.gateLeft) + meshArea(m.gateRight), wallHeights * c.gap, kAreaTol);
  EXPECT_NEAR(meshArea(m.gateLeft), c.left.opening * c.gap, kAreaTol);
  EXPECT_NEAR(meshArea(m.plates), 2 * c.length() * c.height, kAreaTol);
  EXPECT_NEAR(meshArea(m.lid), c.length() * c.gap, kAreaTol);
  Scene closed = s;
  closed.container.left.enabled = false;
  EXPECT_TRUE(containerMeshes(closed).gateLeft.empty());
  EXPECT_NEAR(meshArea(containerMeshes(closed).endWalls), wallHeights * c.gap - c.right.opening * c.gap, kAreaTol);
}

TEST(LiggghtsMesh, NormalsFollowTheWindingAndPointIntoTheCell) {
  for (Real kappa : {0.0, 0.3}) {
    const Scene s = sixTeeth(kappa);
    const Container& c = s.container;
    const ContainerMeshes m = containerMeshes(s);
    int n = 0;
    for (const TriangleMesh* mesh : {&m.base, &m.endWalls, &m.gateLeft, &m.gateRight, &m.plates, &m.lid}) {
      for (const StlTriangle& t : *mesh) {
        const Vec3 cross = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
        ASSERT_GT(cross.norm(), 0);
        EXPECT_NEAR((cross.normalized() - t.normal).norm(), 0, 1e-12);
        // 0.1 mm from the centroid along the normal is inside the cell: between the walls and the
        // plates, below the lid, above the base.
        const Vec3 p = (t.v[0] + t.v[1] + t.v[2]) / 3 + 1e-4 * t.normal;
        EXPECT_GT(p.x(), 0);
        EXPECT_LT(p.x(), c.length());
        EXPECT_GT(p.z(), 0);
        EXPECT_LT(p.z(), c.gap);
        EXPECT_LT(p.y(), c.height);
        EXPECT_GT(p.y(), baseHeight(c, p.x()) - 1e-12);
        ++n;
      }
    }
    EXPECT_GT(n, 20);
  }
}

// The paper's cell (gates enabled, so the end walls have openings and there are panels) with n teeth.
Scene paperCell(int teeth) {
  Scene s = paperDefaultScene();
  s.container.teeth = teeth;
  s.container.height = 0.12;
  return s;
}

// Long cells: a 6.6 mm lid over 0.43 m (10 teeth) to 8.6 m (200 teeth) used to be one rectangle cut into
// two slivers (0.18 degrees at 50 teeth, below LIGGGHTS' 0.256). Cut into cells with sides in a ratio
// below 2, every triangle is a right triangle with legs in a ratio below 2: smallest angle above
// atan(1/2) = 26.57 degrees, longest/shortest edge below sqrt(5). The cells tile each rectangle, so the
// areas stay the closed forms, to the rounding of a few thousand triangle areas (relative 1e-12).
TEST(LiggghtsMesh, LongCellsHaveNoSliversAndCoverTheSameWalls) {
  for (int teeth : {10, 50, 200}) {
    SCOPED_TRACE(teeth);
    const Scene s = paperCell(teeth);
    const Container& c = s.container;
    const ContainerMeshes m = containerMeshes(s);
    const MeshQuality q = meshQuality(m);
    EXPECT_GT(q.minAngleDeg, std::atan(0.5) * 180 / kPi - 1e-9);
    EXPECT_GT(q.minAngleDeg, kLiggghtsSkewedAngleDeg);
    EXPECT_LT(q.maxEdgeRatio, std::sqrt(5.0) + 1e-9);
    for (const TriangleMesh* mesh : {&m.base, &m.endWalls, &m.gateLeft, &m.gateRight, &m.plates, &m.lid}) {
      EXPECT_FALSE(mesh->empty());
      EXPECT_GE(meshQuality(*mesh).minAngleDeg, q.minAngleDeg);
    }
    // At least one cell per gap width along the lid: L / G cells, two triangles each.
    EXPECT_GE(m.lid.size(), 2 * static_cast<std::size_t>(c.length() / c.gap));
    auto near = [](Real got, Real want) { EXPECT_NEAR(got, want, 1e-12 * want); };
    near(meshArea(m.lid), c.length() * c.gap);
    near(meshArea(m.plates), 2 * c.length() * c.height);
    // kappa = 0 (the paper's right-triangle teeth): each tooth a vertical face h and a slope hypot(L, h),
    // less the vertical face on the right end wall; the walls H and H - h high, less the openings.
    ASSERT_EQ(c.asymmetry, 0);
    ASSERT_TRUE(c.left.enabled && c.right.enabled);
    near(meshArea(m.base), (teeth * (c.toothHeight + std::hypot(c.period, c.toothHeight)) - c.toothHeight) * c.gap);
    near(meshArea(m.endWalls), (2 * c.height - c.toothHeight - c.left.opening - c.right.opening) * c.gap);
    near(meshArea(m.gateLeft), c.left.opening * c.gap);
    near(meshArea(m.gateRight), c.right.opening * c.gap);
  }
}

// The base's faces meet vertex to vertex: every edge inside the strip is shared by exactly two
// triangles, and an edge of one triangle only lies on the border (z = 0, z = gap, or the two ends).
TEST(LiggghtsMesh, TheBaseIsOneConformingSurface) {
  const Scene s = paperCell(10);
  const Container& c = s.container;
  const TriangleMesh base = containerMeshes(s).base;
  std::map<std::array<Real, 6>, int> edges;
  for (const StlTriangle& t : base)
    for (int k = 0; k < 3; ++k) {
      Vec3 a = t.v[k], b = t.v[(k + 1) % 3];
      if (std::lexicographical_compare(b.data(), b.data() + 3, a.data(), a.data() + 3)) std::swap(a, b);
      ++edges[{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}];
    }
  const Real L = c.length();
  for (const auto& [e, n] : edges) {
    EXPECT_LE(n, 2);
    if (n == 1) {
      const bool onBorder = (e[2] == 0 && e[5] == 0) || (e[2] == c.gap && e[5] == c.gap) ||
                            (e[0] == 0 && e[3] == 0) || (e[0] == L && e[3] == L);
      EXPECT_TRUE(onBorder) << e[0] << " " << e[1] << " " << e[2] << " -> " << e[3] << " " << e[4] << " " << e[5];
    }
  }
}

TEST(LiggghtsMesh, AsciiStlHasOneFacetPerTriangle) {
  const ContainerMeshes m = containerMeshes(sixTeeth(0));
  const std::string text = stlAsciiText("base", m.base);
  std::size_t facets = 0;
  for (std::size_t p = text.find("facet normal"); p != std::string::npos; p = text.find("facet normal", p + 1)) ++facets;
  EXPECT_EQ(facets, m.base.size());
  EXPECT_EQ(text.rfind("solid base\n", 0), 0u);
  EXPECT_NE(text.find("endsolid base\n"), std::string::npos);
}

TEST(LiggghtsDrive, WallsMoveByTheDriveDisplacementFromItsStart) {
  Drive d;
  d.frequency = 15;
  d.amplitude = 5e-3;
  const Real w = 2 * kPi * d.frequency;
  for (Real t : {0.0, 0.004, 1.0 / 60, 0.05, 1.0 / 30, 0.2}) {
    SCOPED_TRACE(t);
    // X(t) = -x0 cos wt, so X(t) - X(0) = x0 (1 - cos wt): at rest at t = 0 (no jump, zero velocity),
    // 2 x0 after half a period.
    const Vec3 off = liggghtsContainerOffset(d, t);
    EXPECT_NEAR(off.x(), d.amplitude * (1 - std::cos(w * t)), 1e-15);
    EXPECT_EQ(off.y(), 0);
    // LIGGGHTS viblin moves a mesh by A [cos(wt + phase) - cos(phase)]; the deck uses A = x0, phase = pi.
    EXPECT_NEAR(off.x(), d.amplitude * (std::cos(w * t + kPi) - std::cos(kPi)), 1e-15);
  }
  EXPECT_NEAR(liggghtsContainerOffset(d, 1 / (2 * d.frequency)).x(), 2 * d.amplitude, 1e-15);
  d.direction = DriveDirection::Vertical;
  EXPECT_NEAR(liggghtsContainerOffset(d, 1 / (4 * d.frequency)).y(), d.amplitude, 1e-15);
}

TEST(LiggghtsDrive, TheDeckMovesEveryMeshWithPhasePi) {
  const Scene s = sixTeeth(0);
  const LiggghtsFiles f = liggghtsFiles(s, {}, "test");
  for (const auto& [name, text] : f.meshes) {
    const std::string id = name.substr(0, name.size() - 4);
    EXPECT_NE(f.deck.find("fix move_" + id + " all move/mesh mesh " + id +
                          " viblin axis 1 0 0 order 1 amplitude 0.0050000000000000001 phase 3.1415926535897931 period "),
              std::string::npos)
        << id;
  }
  EXPECT_EQ(f.deck.find("wiggle"), std::string::npos);
}

}  // namespace
}  // namespace saw
