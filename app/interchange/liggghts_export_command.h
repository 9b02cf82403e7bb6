// `sawtooth export liggghts SCENE.yaml --out DIR [--set ...]`: the scene as LIGGGHTS input
// (app/interchange/liggghts_deck.h), started as `cd DIR && liggghts -in in.sawtooth`. The beads are the
// state the scene starts its drive from, settled by Sawtooth's own solver (solver.settle_time; none when
// initial_state.skip_settling), so both codes shake the same packing.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runExportCommand(const std::vector<std::string>& args);

// The file with what the export did: the resolved scene, dt, steps, dump interval, the drive, the
// mapping notes. `sawtooth import liggghts` reads it from the dump folder when it is there.
inline constexpr const char* kLiggghtsExportJson = "sawtooth_export.json";

}  // namespace saw
