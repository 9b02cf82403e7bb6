#include "render/box_view.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/cell_cosmetics.h"

namespace saw {

namespace {

// From the upper left, in front: the faces the camera sees are lit.
const Vec3 kLight = Vec3(-0.4, 0.8, 0.45).normalized();

void vertex(const Vec3& p) { glVertex3d(p.x(), p.y(), p.z()); }

// A flat face a-b-c-d (counter-clockwise seen from outside, normal n), shaded by the light.
void face(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& n, const Rgb& rgb, float alpha) {
  const float shade = static_cast<float>(0.55 + 0.45 * std::max(0.0, n.dot(kLight)));
  glColor4f(std::min(1.0f, rgb.r * shade), std::min(1.0f, rgb.g * shade), std::min(1.0f, rgb.b * shade), alpha);
  glBegin(GL_QUADS);
  vertex(a), vertex(b), vertex(c), vertex(d);
  glEnd();
}

// An axis-aligned box [lo, hi], its six faces.
void box(const Vec3& lo, const Vec3& hi, const Rgb& rgb, float alpha) {
  const Real x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  face({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1}, rgb, alpha);
  face({x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {0, 0, -1}, rgb, alpha);
  face({x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0}, {0, 1, 0}, rgb, alpha);
  face({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0}, rgb, alpha);
  face({x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {1, 0, 0}, rgb, alpha);
  face({x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {-1, 0, 0}, rgb, alpha);
}

// The outline of the cell's face at depth z: base polyline, end walls and the top.
void faceOutline(const ContainerOutline& o, Real z, const Rgb& rgb, float alpha) {
  glColor4f(rgb.r * 0.45f, rgb.g * 0.45f, rgb.b * 0.45f, alpha);
  glBegin(GL_LINE_LOOP);
  for (const Vec2& p : o.base) vertex({p.x(), p.y(), z});
  vertex({o.length, o.height, z});
  vertex({0, o.height, z});
  glEnd();
}

}  // namespace

BoxCamera boxCamera(const ContainerOutline& o) {
  // 22 degrees to the left of the plates' normal and 28 degrees above the horizontal.
  constexpr Real yaw = 22 * std::numbers::pi / 180, pitch = 28 * std::numbers::pi / 180;
  const Vec3 centre(0.5 * o.length, 0.5 * o.height, 0.5 * o.gap);
  BoxCamera cam;
  cam.distance = 2.5 * std::max({o.length, o.height, o.gap});
  cam.back = Vec3(-std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
  cam.eye = centre + cam.distance * cam.back;
  cam.right = Vec3(0, 1, 0).cross(cam.back).normalized();
  cam.up = cam.back.cross(cam.right);
  return cam;
}

ProjectedExtent projectedExtent(const ContainerOutline& o, const FrameStyle& style, const BoxCamera& cam) {
  const Cosmetics c = cosmeticsFor(o);
  const Real padX = style.labFrame && style.driveHorizontal ? style.driveAmplitude : 0;
  const Real padY = style.labFrame && !style.driveHorizontal ? style.driveAmplitude : 0;
  ProjectedExtent e{1e300, -1e300, 1e300, -1e300};
  for (const Real x : {-c.wall - padX, o.length + c.wall + padX})
    for (const Real y : {-c.floor - padY, o.height + c.wall + padY})
      for (const Real z : {Real(0), o.gap}) {
        const Vec2 p = cam.project({x, y, z});
        e.x0 = std::min(e.x0, p.x()), e.x1 = std::max(e.x1, p.x());
        e.y0 = std::min(e.y0, p.y()), e.y1 = std::max(e.y1, p.y());
      }
  e.x0 -= c.margin, e.x1 += c.margin, e.y0 -= c.margin, e.y1 += c.margin;
  return e;
}

void loadBoxCamera(const BoxCamera& cam, const ViewBox& box, const Vec2& containerOffset, bool labFrame) {
  const Real n = cam.nearPlane(), scale = n / cam.distance;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(box.x0 * scale, box.x1 * scale, box.y0 * scale, box.y1 * scale, n, cam.farPlane());
  glMatrixMode(GL_MODELVIEW);
  // Column-major: rows of the rotation are the camera axes; the eye goes to the origin.
  const Vec3 &r = cam.right, &u = cam.up, &b = cam.back;
  const double m[16] = {r.x(), u.x(), b.x(), 0, r.y(), u.y(), b.y(), 0, r.z(), u.z(), b.z(), 0,
                        -r.dot(cam.eye), -u.dot(cam.eye), -b.dot(cam.eye), 1};
  glLoadMatrixd(m);
  if (labFrame) glTranslated(containerOffset.x(), containerOffset.y(), 0);
}

void drawBoxBehindBeads(const ContainerOutline& o, const FrameStyle& style) {
  const Cosmetics c = cosmeticsFor(o);
  const Rgb& wall = style.wallColour;
  const Real G = o.gap;
  // The base solid: each segment's top face across the gap, its front face at z = G, and the ends.
  for (std::size_t i = 0; i + 1 < o.base.size(); ++i) {
    const Vec2 &a = o.base[i], &b = o.base[i + 1];
    const Vec2 t = (b - a).normalized();
    const Vec3 n(-t.y(), t.x(), 0);  // up and out of the profile
    face({a.x(), a.y(), G}, {b.x(), b.y(), G}, {b.x(), b.y(), 0}, {a.x(), a.y(), 0}, n, wall, 1);
    if (b.x() == a.x()) continue;
    face({a.x(), -c.floor, G}, {b.x(), -c.floor, G}, {b.x(), b.y(), G}, {a.x(), a.y(), G}, {0, 0, 1}, wall, 1);
  }
  const Vec2 &first = o.base.front(), &last = o.base.back();
  face({0, -c.floor, 0}, {0, -c.floor, G}, {0, first.y(), G}, {0, first.y(), 0}, {-1, 0, 0}, wall, 1);
  face({o.length, -c.floor, G}, {o.length, -c.floor, 0}, {o.length, last.y(), 0}, {o.length, last.y(), G}, {1, 0, 0}, wall, 1);
  // The back plate: a faint fill and its outline, behind everything.
  glDepthMask(GL_FALSE);
  glColor4f(wall.r, wall.g, wall.b, 0.10f);
  glBegin(GL_QUADS);
  vertex({0, 0, 0}), vertex({o.length, 0, 0}), vertex({o.length, o.height, 0}), vertex({0, o.height, 0});
  glEnd();
  faceOutline(o, 0, wall, 0.8f);
  glDepthMask(GL_TRUE);
}

void drawBoxInFrontOfBeads(const ContainerOutline& o, const FrameStyle& style) {
  const Cosmetics c = cosmeticsFor(o);
  const Rgb& wall = style.wallColour;
  const Real G = o.gap, top = o.height + c.wall;
  glDepthMask(GL_FALSE);
  // End walls with their gate openings, and the top bar: translucent, so beads by the walls show.
  for (const bool left : {true, false}) {
    const Real x0 = left ? -c.wall : o.length, x1 = left ? 0 : o.length + c.wall;
    for (const auto& [lo, hi] : wallPieces(o, style, left, -c.floor, top)) box({x0, lo, 0}, {x1, hi, G}, wall, 0.35f);
  }
  box({0, o.height, 0}, {o.length, top, G}, wall, 0.35f);
  // Closed gates that open later: bars across the opening.
  for (const GateView& g : o.gates) {
    if (style.gateIsWall[g.left ? 0 : 1] || g.open) continue;
    const Real x0 = g.left ? -c.wall : o.length, x1 = g.left ? 0 : o.length + c.wall;
    box({x0, g.lower, 0}, {x1, g.upper, G}, style.gateColour, 0.6f);
  }
  // The inlet's funnel at mid-gap.
  if (o.inletEnabled) {
    const Real w = std::max(1.2 * c.wall, 0.004);
    glColor4f(style.gateColour.r, style.gateColour.g, style.gateColour.b, 0.75f);
    glBegin(GL_TRIANGLES);
    vertex({o.inlet.x() - w, o.height, G / 2}), vertex({o.inlet.x() + w, o.height, G / 2});
    vertex({o.inlet.x(), o.height - 1.3 * w, G / 2});
    glEnd();
  }
  // The front plate: barely tinted, with its outline.
  glColor4f(wall.r, wall.g, wall.b, 0.06f);
  glBegin(GL_QUADS);
  vertex({0, 0, G}), vertex({o.length, 0, G}), vertex({o.length, o.height, G}), vertex({0, o.height, G});
  glEnd();
  faceOutline(o, G, wall, 1.0f);
  glDepthMask(GL_TRUE);
}

}  // namespace saw
