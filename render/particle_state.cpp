#include "render/particle_state.h"

#include "sim/container_geometry.h"
#include "sim/drive.h"
#include "sim/observables.h"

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

Sample sampleOfState(const ParticleState& s, const Scene& scene, Real t) {
  std::vector<Real> densities;
  for (const Species& sp : scene.species) densities.push_back(sp.density);
  const HeavyLight hl = heavyAndLightSpecies(densities);
  Sample out;
  out.t = t;
  out.nBeads = static_cast<int>(s.size());
  const HalfCounts c = countHalves(s.x, s.species, hl.heavy, hl.light, scene.container.length() / 2);
  out.nLeftHeavy = c.leftHeavy;
  out.nLeftLight = c.leftLight;
  out.nRightHeavy = c.rightHeavy;
  out.nRightLight = c.rightLight;
  if (hl.light >= 0) {
    out.q = separationFactor(c);
    out.dxCm = centreOfMassDifference(s.x, s.species, hl.heavy, hl.light);
  }
  return out;
}

StateFit stateFitOf(const ParticleState& s, const Scene& scene) {
  const Container& c = scene.container;
  const Real length = c.length(), height = c.height, gap = c.gap;
  StateFit fit;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Real x = s.x[i], y = s.y[i], z = s.z[i];
    // A centre within a tenth of its radius of a wall is a bead resting on it (contact overlaps are
    // far smaller than that); deeper is a bead the scene's walls would cut.
    const Real tol = 0.1 * s.radius[i];
    const bool far = x < -length || x > 2 * length || y < -length || y > height + length;
    const bool inside = !far && (x < -tol || x > length + tol || y > height + tol || y < baseHeight(c, x) - tol ||
                                 (scene.model.dimension == Dimension::Slab ? false : (z < -tol || z > gap + tol)));
    if (far && fit.farOutside++ == 0) fit.firstOutside = static_cast<int>(i);
    if (inside && fit.insideWalls++ == 0) fit.firstInside = static_cast<int>(i);
  }
  return fit;
}

Vec2 driveOffset(const Scene& scene, Real t) {
  // The solver's own analytic drive, so a re-rendered state sits exactly where the run drew it.
  const Vec3 d = driveAt(scene.drive, t).displacement;
  return {d.x(), d.y()};
}

}  // namespace saw
