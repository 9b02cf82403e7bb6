// A run that starts from another run's checkpoint (scene key initial_state.checkpoint), after LAMMPS'
// read_restart followed by new settings. The new run takes the checkpoint's state — beads, time (and with
// it the drive phase), contact history, integrator history, RNG, exit counts — and the samples so far,
// and runs it under its own scene. The scene may change what the bead set and the container do not
// depend on: materials, friction, drive, model laws, solver.dt, outputs. A change to the bead set (the
// species list, a species' name, count, diameter or density), the model's dimension or the container's
// geometry (teeth, period, tooth height, asymmetry, orientation, height, gap, gate openings) cannot carry
// over and is refused, naming the key.
//
// What a change does at the restart time t0: the drive continues as X(t) = -x0 cos(omega t) with the new
// values (so its phase is continuous when the frequency is unchanged); new laws act from the first force
// evaluation after t0; a new solver.dt keeps t0 (and Gear's scaled derivatives are rescaled to it); the
// energy ledger starts again at t0 when anything but the outputs changed, since the energy stored in the
// contacts depends on the laws. With no key changed the run continues exactly as the checkpoint's run
// would have (series, particles and state hash byte for byte).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/run/checkpoint_file.h"
#include "sim/log_sink.h"
#include "sim/scene.h"

namespace saw {

class World;

struct ChangedKey {
  std::string key;       // "drive.frequency", "species[1].youngs"
  std::string from, to;  // the values as JSON ("15", "\"verlet\""); empty when the key is new or gone
};

struct Restart {
  std::string checkpointPath;        // the checkpoint.bin read
  Real time = 0;                     // simulated time at the restart [s]
  std::vector<ChangedKey> changed;   // every key of the resolved scene that differs, in key order
  RunProgress progress;              // the samples so far (the outputs start afresh)
};

// The keys of the resolved scene `to` that differ from `from` (both resolvedSceneJson texts), with
// initial_state.* left out: it says where a run starts, not how it runs.
std::vector<ChangedKey> changedSceneKeys(const std::string& from, const std::string& to);

// The world the scene's initial_state.checkpoint continues, and what the restart changed. Throws
// SceneError (exit 2) for a change that cannot carry over, naming the key, and CheckpointError for a
// checkpoint that is missing or unreadable.
std::unique_ptr<World> restartWorld(const Scene& scene, LogSink log, Restart& out);

// One line for the run's log: where it restarts, at what time, and every changed key.
std::string describeRestart(const Restart& r);

}  // namespace saw
