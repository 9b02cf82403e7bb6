// The perspective view of output.view: perspective. The camera stands in front of the cell (+z, beyond
// the front plate), above and to the left of it, looking at the box centre, far enough (2.5 x the
// largest side) that the perspective stays mild; it is fixed in the lab, so the box shakes in it as in
// the side view. Distances in the picture are "projected metres": lengths in the plane through the box
// centre that faces the camera, so fitView can place the box as it places the side view.
#pragma once

#include "render/frame_renderer.h"
#include "sim/frame_view.h"

namespace saw {

struct BoxCamera {
  Vec3 eye{0, 0, 1};
  Vec3 right{1, 0, 0}, up{0, 1, 0}, back{0, 0, 1};  // orthonormal; the camera looks along -back
  Real distance = 1;                                  // eye to box centre [m]

  Vec3 toCamera(const Vec3& p) const {
    const Vec3 d = p - eye;
    return {d.dot(right), d.dot(up), d.dot(back)};
  }
  // Distance in front of the camera along its view direction [m].
  Real depth(const Vec3& p) const { return -toCamera(p).z(); }
  // Projected metres (see above).
  Vec2 project(const Vec3& p) const {
    const Vec3 c = toCamera(p);
    return Vec2(c.x(), c.y()) * (distance / -c.z());
  }
  // Near and far clipping distances that hold the whole box and its travel.
  Real nearPlane() const { return 0.25 * distance; }
  Real farPlane() const { return 2.0 * distance; }
};

BoxCamera boxCamera(const ContainerOutline& o);

// The projected extent of the cell solid (walls, floor, top, both plates) over the drive's travel in
// the lab frame, grown by the side view's margin: [x0, x1] x [y0, y1] in projected metres.
struct ProjectedExtent {
  Real x0, x1, y0, y1;
};
ProjectedExtent projectedExtent(const ContainerOutline& o, const FrameStyle& style, const BoxCamera& cam);

// Sets GL's projection and model-view for the window `box` (from fitView) and the container's
// lab-frame offset.
void loadBoxCamera(const BoxCamera& cam, const ViewBox& box, const Vec2& containerOffset, bool labFrame);

// The opaque base solid and the back plate's outline: drawn before the beads, writing depth.
void drawBoxBehindBeads(const ContainerOutline& o, const FrameStyle& style);
// The end walls, top bar, gates and the front plate, translucent: drawn after the beads.
void drawBoxInFrontOfBeads(const ContainerOutline& o, const FrameStyle& style);

}  // namespace saw
