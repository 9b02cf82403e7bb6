#include "render/particle_state.h"

#include "sim/drive.h"

namespace saw {

FrameView frameViewOf(const ParticleState& s, const Scene& scene, const ContainerOutline& outline, Real t,
                      Vec2 containerOffset) {
  FrameView v;
  v.time = t;
  v.sceneName = scene.name;
  v.look = lookOf(scene);
  v.outline = &outline;
  v.containerOffset = containerOffset;
  v.x = s.x;
  v.y = s.y;
  v.z = s.z;
  v.radius = s.radius;
  v.species = s.species;
  v.id = s.id;
  return v;
}

Vec2 driveOffset(const Scene& scene, Real t) {
  // The solver's own analytic drive, so a re-rendered state sits exactly where the run drew it.
  const Vec3 d = driveAt(scene.drive, t).displacement;
  return {d.x(), d.y()};
}

}  // namespace saw
