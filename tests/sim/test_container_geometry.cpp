// The cell's wall features (sim/container_geometry.h): sawtooth heights, face normals, convex vertices,
// valley and apex contacts through World, and gate openings (docs/MODEL.md §1.1).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/base_height_bound.h"
#include "sim/container_geometry.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

constexpr ToothOrientation kOrientations[] = {ToothOrientation::SteepLeft, ToothOrientation::SteepRight};

Container container(Real kappa, ToothOrientation o) {
  Container c;
  c.asymmetry = kappa;
  c.orientation = o;
  return c;
}

// Mirror x for SteepRight (the profile is the SteepLeft one read from the right wall).
Real mirrored(const Container& c, Real x) { return c.orientation == ToothOrientation::SteepRight ? c.length() - x : x; }

// Apex h at x = kL + W, valley 0 at x = kL (kappa > 0), mid-face h/2; 1e-9 m covers the rounding of
// fmod(x, L) times the face slope (< 3.3). For kappa = 0 the apex is the top of the vertical face, so
// it is probed 1 nm inside the gentle face.
TEST(Geometry, BaseHeightAtApexAndValley) {
  for (Real kappa : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5})
    for (ToothOrientation o : kOrientations) {
      SCOPED_TRACE(::testing::Message() << "kappa=" << kappa << (o == ToothOrientation::SteepLeft ? " left" : " right"));
      const Container c = container(kappa, o);
      const Real L = c.period, W = kappa * L, h = c.toothHeight;
      for (int k = 0; k < c.teeth; ++k) {
        const Real x0 = k * L;
        const Real apexProbe = kappa > 0 ? W : 1e-9;
        EXPECT_NEAR(baseHeight(c, mirrored(c, x0 + apexProbe)), h, 1e-9 + h * apexProbe / L * (kappa == 0));
        EXPECT_NEAR(baseHeight(c, mirrored(c, x0 + W + (L - W) / 2)), h / 2, 1e-9);
        if (kappa > 0) {
          EXPECT_NEAR(baseHeight(c, mirrored(c, x0 + W / 2)), h / 2, 1e-9);
          EXPECT_NEAR(baseHeight(c, mirrored(c, x0 + 1e-12)), 0, 1e-9);
        }
        EXPECT_NEAR(baseHeight(c, mirrored(c, x0 + L - 1e-12)), 0, 1e-9);
      }
      // The face inclinations of docs/MODEL.md §1.1 (kappa = 0.3: 47.34 and 24.94 deg).
      if (kappa == 0.3) {
        EXPECT_NEAR(std::atan(h / W) * 180 / kPi, 47.34, 0.01);
        EXPECT_NEAR(std::atan(h / (L - W)) * 180 / kPi, 24.94, 0.01);
      }
    }
}

// Every face's normal is a unit vector pointing into the cell: a point 0.1 mm off the face's middle
// along +normal is inside, along -normal outside.
TEST(Geometry, NormalsPointIntoTheCell) {
  for (Real kappa : {0.0, 0.2, 0.5})
    for (ToothOrientation o : kOrientations)
      for (bool open : {false, true}) {
        Scene s = paperDefaultScene();
        s.container = container(kappa, o);
        const ContainerGeometry g = buildGeometry(s, open, open, 3e-3);
        const Container& c = s.container;
        auto inside = [&](const Vec2& q) {
          return q.x() > 0 && q.x() < c.length() && q.y() < c.height && q.y() > baseHeight(c, q.x());
        };
        ASSERT_GE(g.faces.size(), static_cast<std::size_t>(c.teeth + 3));
        for (const WallFace& f : g.faces) {
          SCOPED_TRACE(::testing::Message() << "kappa=" << kappa << " face (" << f.a.transpose() << ") -> (" << f.b.transpose() << ")");
          EXPECT_NEAR(f.normal.norm(), 1, 1e-12);
          EXPECT_NEAR(f.normal.dot(f.tangent), 0, 1e-12);
          const Vec2 m = 0.5 * (f.a + f.b);
          EXPECT_TRUE(inside(m + 1e-4 * f.normal));
          EXPECT_FALSE(inside(m - 1e-4 * f.normal));
        }
      }
}

// Convex base vertices are exactly the apexes (y = h): one per tooth, except for kappa = 0 where the
// apex at an end wall is a concave corner with it (teeth - 1). Valleys (y = 0) have none.
TEST(Geometry, ApexVerticesOnlyNoValleyVertices) {
  for (Real kappa : {0.0, 0.1, 0.3, 0.5})
    for (ToothOrientation o : kOrientations) {
      SCOPED_TRACE(::testing::Message() << "kappa=" << kappa);
      Scene s = paperDefaultScene();
      s.container = container(kappa, o);
      const ContainerGeometry g = buildGeometry(s, false, false, 3e-3);
      int apexes = 0;
      for (const WallVertex& v : g.vertices) {
        ASSERT_EQ(v.kind, WallKind::Base) << "closed gates have no end-wall vertices";
        EXPECT_NEAR(v.p.y(), s.container.toothHeight, 1e-15);
        // The profile peaks there (for kappa = 0 one side is the vertical face).
        const Real hi = std::max(baseHeight(s.container, v.p.x() - 1e-9), baseHeight(s.container, v.p.x() + 1e-9));
        EXPECT_NEAR(hi, s.container.toothHeight, 1e-8);
        EXPECT_GE(v.adjacent[0], 0);
        EXPECT_GE(v.adjacent[1], 0);
        ++apexes;
      }
      EXPECT_EQ(apexes, kappa == 0 ? s.container.teeth - 1 : s.container.teeth);
    }
}

// An open gate leaves an opening [lower, lower + opening] in its end wall, with two convex edge
// vertices; the other wall stays whole.
TEST(Geometry, OpenGateHasOpeningAndTwoEdges) {
  Scene s = paperDefaultScene();
  const ContainerGeometry g = buildGeometry(s, true, false, 3e-3);
  const Real lower = s.container.left.lower, upper = lower + s.container.left.opening;
  int edges = 0, leftFaces = 0, rightFaces = 0;
  for (const WallVertex& v : g.vertices)
    if (v.kind == WallKind::EndWall) {
      ++edges;
      EXPECT_EQ(v.p.x(), 0);
      EXPECT_TRUE(std::abs(v.p.y() - lower) < 1e-15 || std::abs(v.p.y() - upper) < 1e-15) << v.p.y();
    }
  EXPECT_EQ(edges, 2);
  for (const WallFace& f : g.faces) {
    if (f.kind != WallKind::EndWall) continue;
    const Real y0 = std::min(f.a.y(), f.b.y()), y1 = std::max(f.a.y(), f.b.y());
    if (f.a.x() == 0) {
      ++leftFaces;
      EXPECT_TRUE(y1 <= lower + 1e-15 || y0 >= upper - 1e-15) << "face covers the opening: " << y0 << ".." << y1;
    } else {
      ++rightFaces;
      EXPECT_NEAR(y1, s.container.height, 1e-15);
    }
  }
  EXPECT_EQ(leftFaces, 2);
  EXPECT_EQ(rightFaces, 1);
  EXPECT_TRUE(g.leftOpen);
  EXPECT_FALSE(g.rightOpen);
}

// A frictionless, gravity-free world with kappa = 0.3 teeth, and the wall force on one bead at rest
// (no damping at zero velocity): F = K delta^1.5 summed over its wall contacts.
struct StaticProbe {
  Scene scene;
  Vec2 valley, apex, n1, n2, na, nb;  // valley of tooth 1/2 and its face normals; apex of tooth 3
};

StaticProbe probeScene() {
  StaticProbe s;
  s.scene = test::flatFloorScene();
  s.scene.container.toothHeight = 0.014;
  s.scene.container.asymmetry = 0.3;
  s.scene.container.orientation = ToothOrientation::SteepLeft;
  s.scene.model.gravity = 0;
  s.scene.model.damping = DampingMode::PaperLiteral;  // beads at rest: damping plays no role
  test::removeFriction(s.scene);
  const Real L = s.scene.container.period, W = 0.3 * L, h = 0.014;
  auto normal = [](Vec2 a, Vec2 b) {
    const Vec2 t = (b - a).normalized();
    return Vec2(-t.y(), t.x());
  };
  s.valley = Vec2(L, 0);
  s.n1 = normal(Vec2(W, h), s.valley);          // falling face of tooth 0
  s.n2 = normal(s.valley, Vec2(L + W, h));      // rising face of tooth 1
  s.apex = Vec2(3 * L + W, h);
  s.na = normal(Vec2(3 * L, 0), s.apex);
  s.nb = normal(s.apex, Vec2(4 * L, 0));
  return s;
}

Vec3 wallForceAt(const Scene& scene, const Vec2& centre) {
  World w(scene, InitialFill::Empty);
  w.addBead(test::kSteel, Vec3(centre.x(), centre.y(), scene.container.gap / 2));
  w.sample();  // primes: forces at the initial state
  const auto& p = w.particles();
  return Vec3(p.force[0][0], p.force[1][0], 0);
}

// A bead in a valley, at overlap delta with both faces, touches both (two face contacts, no vertex):
// F = K delta^1.5 (n1 + n2), to round-off (1e-9 relative).
TEST(Geometry, ValleyBeadTouchesBothFaces) {
  const StaticProbe s = probeScene();
  const Real R = 3e-3, delta = 1e-6;
  Eigen::Matrix2d A;
  A.row(0) = s.n1.transpose();
  A.row(1) = s.n2.transpose();
  const Vec2 c = s.valley + A.inverse() * Vec2(R - delta, R - delta);
  const ContainerGeometry g = buildGeometry(s.scene, false, false, R);
  int touching = 0;
  for (const WallFace& f : g.faces) {
    const FaceDistance fd = distanceToFace(f, c);
    if (fd.inside && fd.signedDistance < R && fd.signedDistance > -R) ++touching;
  }
  for (const WallVertex& v : g.vertices) EXPECT_GT((c - v.p).norm(), R);
  EXPECT_EQ(touching, 2);
  const Real K = test::hertzWall(s.scene, test::kSteel).K;
  const Vec2 expected = K * std::pow(delta, 1.5) * (s.n1 + s.n2);
  const Vec3 f = wallForceAt(s.scene, c);
  EXPECT_NEAR(f.x(), expected.x(), 1e-9 * expected.norm());
  EXPECT_NEAR(f.y(), expected.y(), 1e-9 * expected.norm());
}

// A bead over an apex, outside both faces' extents, gets one vertex contact with the radial normal
// (c - apex)/|c - apex|: F = K delta^1.5 u.
TEST(Geometry, ApexBeadGetsRadialVertexContact) {
  const StaticProbe s = probeScene();
  const Real R = 3e-3, delta = 1e-6;
  const Vec2 u = (s.na + s.nb).normalized();
  const Vec2 c = s.apex + (R - delta) * u;
  const ContainerGeometry g = buildGeometry(s.scene, false, false, R);
  for (const WallFace& f : g.faces) {
    const FaceDistance fd = distanceToFace(f, c);
    EXPECT_FALSE(fd.inside && fd.signedDistance < R && fd.signedDistance > -R);
  }
  const Real K = test::hertzWall(s.scene, test::kSteel).K;
  const Vec3 f = wallForceAt(s.scene, c);
  const Real expected = K * std::pow(delta, 1.5);
  EXPECT_NEAR(f.norm(), expected, 1e-9 * expected);
  EXPECT_NEAR(f.x() / f.norm(), u.x(), 1e-9);
  EXPECT_NEAR(f.y() / f.norm(), u.y(), 1e-9);
  // Not the bisector by accident: off-bisector placements also give the radial direction.
  const Vec2 u2 = (0.3 * s.na + 0.7 * s.nb).normalized();
  const Vec3 f2 = wallForceAt(s.scene, s.apex + (R - delta) * u2);
  EXPECT_NEAR(f2.x() / f2.norm(), u2.x(), 1e-9);
  EXPECT_NEAR(f2.y() / f2.norm(), u2.y(), 1e-9);
}

// The per-step test whether a bead may be under the base uses a bound on the base height, and only a
// flagged chunk gets the exact test: a bound below the true height anywhere would let a bead that
// tunnelled through the base go unreported. Checked against baseHeight() at 20,000 points per cell and
// at every period end and its neighbouring doubles (where the bound's period index may be an ulp off),
// for each kappa and orientation; away from the period ends it exceeds the height by at most 1e-11 m,
// so it flags nothing the exact test would not.
TEST(Geometry, TheBaseHeightBoundIsNeverBelowTheBase) {
  for (Real kappa : {0.0, 0.1, 0.3, 0.5})
    for (ToothOrientation o : kOrientations) {
      const Container c = container(kappa, o);
      const BaseHeightBound bound(c);
      const Real len = c.length();
      std::vector<Real> xs;
      for (int k = 0; k <= 20000; ++k) xs.push_back(len * k / 20000);
      for (int t = 0; t <= c.teeth; ++t) {
        const Real x0 = std::min(len, t * c.period);
        for (Real x : {x0, std::nextafter(x0, 0.0), std::nextafter(x0, len), x0 + 5e-10, x0 - 5e-10,
                       x0 + kappa * c.period, std::nextafter(x0 + kappa * c.period, 0.0)})
          if (x >= 0 && x <= len) xs.push_back(x);
      }
      for (Real x : xs) {
        const Real h = baseHeight(c, x), b = bound(x);
        ASSERT_GE(b, h) << "kappa " << kappa << " x = " << x;
        const Real u = std::fmod(mirrored(c, x), c.period);
        if (u > 2e-9 && u < c.period - 2e-9) {
          EXPECT_LT(b - h, 1e-11) << "kappa " << kappa << " x = " << x;
        }
      }
    }
}

}  // namespace
}  // namespace saw
