// Initial states from files (scene key initial_state): a particle file of a run (particles_*.csv, the
// contract format of app/run/particle_csv.h) or a LAMMPS / LIGGGHTS data file (read_data; atom_style
// sphere or granular: "id type diameter density x y z", an optional Velocities section
// "id vx vy vz wx wy wz"; atom types mapped to species by initial_state.types). Coordinates are the
// container frame in metres: x from the left wall, y up from the lowest point of the base, z across
// the gap.
//
// Every bead is checked before the run starts: a known species whose diameter the file agrees with,
// finite numbers, a centre inside the cell and above the base, overlaps with other beads and the
// walls within initial_state.max_overlap. A failure is a SceneError naming the file, the line and the
// bead (exit 2).
#pragma once

#include <memory>
#include <vector>

#include "sim/log_sink.h"
#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

class World;

struct InitialBead {
  int line = 0;   // in the file, for messages
  int id = 0;
  int species = 0;
  Vec3 pos{0, 0, 0}, vel{0, 0, 0}, omega{0, 0, 0};
};

// Reads and checks scene.initialState.file. Throws SceneError (or ParticleCsvError) on bad input.
std::vector<InitialBead> readInitialState(const Scene& scene);

// The world a fresh run starts from: the seeded random lattice, the scene's initial-state file, or the
// checkpoint it restarts from (app/run/restart_state.h).
std::unique_ptr<World> makeInitialWorld(const Scene& scene, LogSink log);

}  // namespace saw
