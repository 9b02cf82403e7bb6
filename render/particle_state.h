// A saved particle state (the particles_<t>.csv format: header id,species,x,y,z,vx,vy,vz,wx,wy,wz with
// the species by name, positions in the container frame [m]) as the renderer needs it, and the frame
// view over it. Used by `sawtooth render`, the regression fixtures and the benchmark.
#pragma once

#include <string>
#include <vector>

#include "sim/frame_view.h"
#include "sim/scene.h"

namespace saw {

struct ParticleState {
  std::vector<Real> x, y, z, radius;  // container frame [m]
  std::vector<int> species, id;
  std::size_t size() const { return x.size(); }
};

// Radii come from the scene's species diameters. Throws std::runtime_error "FILE:LINE: reason" on a
// missing file, a wrong header, a malformed row or a species the scene does not define.
ParticleState readParticleCsv(const std::string& path, const Scene& scene);
// Writes the same format (velocities zero); atomic.
void writeParticleCsv(const std::string& path, const ParticleState& state, const Scene& scene);

// A view of the state at time t; outline and scene must outlive it.
FrameView frameViewOf(const ParticleState& state, const Scene& scene, const ContainerOutline& outline, Real t,
                      Vec2 containerOffset = {0, 0});

// The drive's container offset at time t (sim/drive.h: X(t) = -x0 cos(2 pi f t), at rest at -x0 before t = 0).
Vec2 driveOffset(const Scene& scene, Real t);

}  // namespace saw
