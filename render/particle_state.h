// A saved particle state as the renderer needs it (positions in the container frame, radii, species
// indices, ids), and the frame view over it. Read from and written to particles_<t>.csv by
// app/run/particle_state_io.h; used by `sawtooth render`, the regression fixtures and the benchmark.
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

// A view of the state at time t; outline and scene must outlive it.
FrameView frameViewOf(const ParticleState& state, const Scene& scene, const ContainerOutline& outline, Real t,
                      Vec2 containerOffset = {0, 0});

// The drive's container offset at time t (sim/drive.h: X(t) = -x0 cos(2 pi f t), at rest at -x0 before t = 0).
Vec2 driveOffset(const Scene& scene, Real t);

}  // namespace saw
