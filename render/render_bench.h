// `sawtooth bench-render`: frames per second of rendering alone (GL + readback + downsample + captions
// + inset) and of rendering + H.264 encoding at 1280 x 720, for 500, 2000 and 8000 beads in random
// beds, plus the cost of each supersampling factor. Prints a table, or JSON with json = true.
#pragma once

#include <cstdint>

#include "render/particle_state.h"

namespace saw {

// Returns the exit code (0, or 1 when the renderer cannot start).
int runRenderBench(bool json);

// n beads of the scene's species (alternating) on a jittered hexagonal lattice filling the bottom of
// the cell of `scene`; bead diameter shrinks when n would not fit. Deterministic for a seed.
ParticleState benchBed(const Scene& scene, int n, std::uint64_t seed);

}  // namespace saw
