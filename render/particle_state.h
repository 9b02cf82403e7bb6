// A saved particle state as the renderer needs it (positions in the container frame, radii, species
// indices, ids), and the frame view over it. Read from and written to particles_<t>.csv by
// app/run/particle_state_io.h; used by `sawtooth render`, the regression fixtures and the benchmark.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sim/frame_view.h"
#include "sim/sample.h"
#include "sim/scene.h"

namespace saw {

struct ParticleState {
  std::vector<Real> x, y, z, radius;  // container frame [m]
  std::vector<int> species, id;
  Real time = std::numeric_limits<Real>::quiet_NaN();  // simulated time of the state [s]; NaN: unknown
  std::size_t size() const { return x.size(); }
};

// A view of the state at time t; outline and scene must outlive it.
FrameView frameViewOf(const ParticleState& state, const Scene& scene, const ContainerOutline& outline, Real t,
                      Vec2 containerOffset = {0, 0});

// The observables of the state (paper eqs. 4 and 5: q, Delta x_cm and the half counts) at time t, as
// the run's series row would give them for the beads inside the cell.
Sample sampleOfState(const ParticleState& state, const Scene& scene, Real t);

// How a state sits in a scene's cell: beads whose centre lies inside a wall (below the sawtooth base,
// beyond an end wall or the lid, or in a front or back plate) by more than a tolerance, and beads far
// outside the cell (more than a cell length away: not from this scene at all).
struct StateFit {
  int insideWalls = 0, farOutside = 0;
  int firstInside = -1, firstOutside = -1;  // index of an example of each, -1 if none
};
StateFit stateFitOf(const ParticleState& state, const Scene& scene);

// The drive's container offset at time t (sim/drive.h: X(t) = -x0 cos(2 pi f t), at rest at -x0 before t = 0).
Vec2 driveOffset(const Scene& scene, Real t);

}  // namespace saw
