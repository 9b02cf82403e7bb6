// The `sweep:` block of a scene file, read with the scene reader's key machinery: its keys are one table
// (sweepBlockKeys, also the `sweep` row of the scene's key table, so `sawtooth keys` and docs/SCENES.md
// list them), and a misspelled or misplaced key, a wrong value or a key nobody reads is a SceneError
// with file:line:column, the key path and, for a key, "did you mean". What the block means for the runs
// (the expanded axes, the checks of each value against the scene) is app/studies/sweep_spec.h's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/real.h"

namespace saw {

struct SceneKey;

// One varied parameter. Plain form `container.asymmetry: [0, 0.1]`: name = key = the key path.
// Linked form `mu: {keys: [species[*].plate_friction.static, ...], values: [...]}`: every key gets
// the same value; `species[*]` stands for every species of the scene (expanded by sweep_spec).
struct SweepAxis {
  std::string name;                 // column name in aggregate.csv and folder names
  std::vector<std::string> keys;    // key paths
  std::vector<std::string> values;  // YAML scalars as written
  int line = 0;                     // of the axis in the scene file
};

struct SweepBlock {
  std::vector<SweepAxis> axes;      // empty: a seed ensemble of one parameter point
  std::vector<std::uint64_t> seeds{1};
  Real averageFrom = 0;             // [s] start of the <q>_t window; the window ends at the run's end
  // [s] early_window: a second, earlier window inside each run whose numbers a report shows beside the
  // main window's (Figs. 5-7: the window of shorter runs); earlyTo <= 0: none.
  Real earlyFrom = 0, earlyTo = 0;
  int earlyWindowLine = 0, earlyWindowColumn = 0;  // of early_window in the scene file
  bool render = false;              // children render (snapshots, movie) instead of --no-render
  std::vector<std::string> sets;    // sweep.set: overrides applied to every run
  bool applyQuick = false;          // read: apply the block's quick: map over it (--quick)
};

// The keys of the `sweep:` map: vary, seeds, average_from, early_window, render, set, quick.
const SceneKey& sweepBlockKeys();

// Overlays the scene text's top-level `sweep:` map onto block (and its quick: map over it when
// block.applyQuick). Returns false when the text has no sweep block. Throws SceneError.
bool readSweepBlock(const std::string& text, const std::string& displayName, SweepBlock& block);

// Overlays one command-line override `sweep.KEY=VALUE` (seeds, average_from or render: the axes and the
// sets of a sweep are edited in its scene file). Throws SceneError naming the override.
void applySweepOverride(const std::string& override, SweepBlock& block);

}  // namespace saw
