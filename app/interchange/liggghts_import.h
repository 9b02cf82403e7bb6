// LIGGGHTS dumps as a Sawtooth series: the paper's observables (sim/observables.h) of every frame, in the
// container frame (the deck's positions minus the container's displacement X(t) - X(0),
// app/interchange/liggghts_deck.h), so that `plot`, `figures` and `compare` read a LIGGGHTS run like one
// of ours.
//
// A bead has left through a gate from the first frame that shows its centre beyond an end wall
// (x < 0: left, x > length: right) until it is gone (LIGGGHTS drops it once it leaves the box). A bead
// that vanishes without a frame showing it outside (it left and was dropped between two dumps) counts as
// leaving on the side of its last position. A bead id that the first frame lacks was inserted.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "app/interchange/liggghts_dump.h"
#include "sim/sample.h"
#include "sim/scene.h"

namespace saw {

struct LiggghtsImport {
  std::vector<Sample> series;  // one per frame, t = step * dt
  int initialBeads = 0;        // in the first frame
  int exited = 0;              // seen outside or vanished, all species
  int vanished = 0;            // of those, never seen outside (between dumps)
};

// heavy and light are species indices (World::heavySpecies / lightSpecies); light < 0: one species.
// Throws std::runtime_error naming the file and the atom for an atom type that is not a species.
LiggghtsImport importLiggghtsFrames(const Scene& scene, Real dt, int heavy, int light,
                                    const std::vector<DumpFrame>& frames);

// One key in which the import's resolved scene differs from the export's: its path ("drive.frequency",
// "species[0].count") and each side's JSON value ("absent" where a side lacks the key).
struct SceneMismatch {
  std::string key, exported, imported;
};
// Every leaf key whose value differs between two resolved scenes (the export's, the import's).
std::vector<SceneMismatch> sceneMismatches(const nlohmann::json& exported, const nlohmann::json& imported);

// `sawtooth import liggghts DUMP_PATTERN_OR_DIR --scene SCENE.yaml --out DIR [--set ...]`.
int runImportCommand(const std::vector<std::string>& args);

}  // namespace saw
