// A scene as LIGGGHTS 3.8 input: the deck (in.sawtooth), the data file of the initial beads and the STL
// meshes of the container, all as text; app/interchange/liggghts_export_command.h writes them.
//
// Frame: the deck's coordinates are the container frame at the drive's start (t = 0), so the data file
// holds the beads exactly as Sawtooth has them. The meshes then move by X(t) - X(0) = x0 (1 - cos wt)
// along the drive axis (sim/drive.h: X(t) = -x0 cos wt), which is `fix move/mesh viblin` with amplitude x0
// and phase pi: LIGGGHTS moves a viblin mesh by A [cos(wt + phase) - cos(phase)] from where it was read.
// (`wiggle` moves by A sin wt: a quarter period off, with the wrong start velocity.) Time in the deck is
// step * dt from the first step of the deck.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

struct LiggghtsBead {
  int id = 1;          // LIGGGHTS atom id (>= 1): the Sawtooth bead id + 1
  int species = 0;     // atom type - 1
  Vec3 pos{0, 0, 0}, vel{0, 0, 0}, omega{0, 0, 0};  // container frame at t = 0 [m, m/s, rad/s]
};

struct LiggghtsFiles {
  std::string deck;                                        // in.sawtooth
  std::string data;                                        // initial_state.data
  std::vector<std::pair<std::string, std::string>> meshes; // STL file name, its text
  std::string inlet;                                       // inlet.liggghts (app/interchange/liggghts_inlet.h); empty without an inlet
  // What the deck expresses differently from the scene, one line each ("model.tangential: haff_werner ->
  // tangential history (...)"); also at the top of the deck.
  std::vector<std::string> notes;
  // The meshes' quality, checked against LIGGGHTS' limits (app/interchange/stl_mesh.h), one line: the
  // triangle count, the smallest angle and the largest edge ratio.
  std::string meshSummary;
  long steps = 0;      // time steps of the whole run (variable nsteps)
  long dumpEvery = 0;  // steps between dumps
  long thermoEvery = 0;  // steps between LIGGGHTS' thermo lines: one simulated second (a tenth of a shorter run)
};

// The deck and the files it reads. initialSource says where the beads came from (for the deck's header).
// Throws std::runtime_error, naming the mesh, where a mesh has a triangle LIGGGHTS would refuse or warn of.
LiggghtsFiles liggghtsFiles(const Scene& scene, const std::vector<LiggghtsBead>& beads,
                            const std::string& initialSource);

// The command that runs the deck in its folder: "liggghts -in in.sawtooth -var nsteps N", on ranks > 1
// through "mpirun -np R", which Open MPI refuses to start as root without --allow-run-as-root.
std::string liggghtsRunCommand(long steps, int ranks, bool asRoot);

// A number as the deck writes it: %.17g, so LIGGGHTS reads back the same double.
std::string liggghtsNumber(double v);

struct LiggghtsMaterials;

// The pieces of a deck that other decks share (the validation's impact deck): the contact model words
// ("model hertz tangential history rolling_friction cdt"), the material fixes m1 .. m5, and the data file
// of beads in a box [lo, hi] (atom_style granular, with velocities).
std::string liggghtsContactModel(const Scene& scene);
std::string liggghtsMaterialFixes(const Scene& scene, const LiggghtsMaterials& mat);
std::string liggghtsDataFile(const Scene& scene, const LiggghtsMaterials& mat, const std::vector<LiggghtsBead>& beads,
                             const std::string& source, const Vec3& lo, const Vec3& hi);

// The container's displacement in the deck's frame at drive time t >= 0: X(t) - X(0) along the axis.
Vec3 liggghtsContainerOffset(const Drive& drive, Real t);

// The names the deck uses: the input file, the data file, and the dump files (one per dump, the step
// in place of the *).
inline constexpr const char* kLiggghtsDeck = "in.sawtooth";
inline constexpr const char* kLiggghtsData = "initial_state.data";
inline constexpr const char* kLiggghtsDumpPattern = "dump.*.liggghts";

}  // namespace saw
