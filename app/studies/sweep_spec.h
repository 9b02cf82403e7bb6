// The `sweep:` block of a scene: which keys vary over which values, the seeds, and the averaging
// window. The block is read by the scene reader's key table (app/scene/sweep_block.h) and validated
// before any run starts: an unknown key under `sweep`, an empty value list or a value that the scene
// reader rejects is a SceneError naming file:line:column. The scene without its sweep block is kept as text, so the runs
// can be read (and frozen into the sweep folder) even by a reader that does not know `sweep`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/scene/scene_error.h"
#include "app/scene/sweep_block.h"

namespace saw {

// The block as read (axes with species[*] expanded, seeds, window, render), and what the runs need.
struct SweepSpec : SweepBlock {
  std::string scenePath;            // the scene file as given
  std::string sceneText;            // the file with its sweep block blanked (line numbers kept)
  bool hasSweepBlock = false;
  std::vector<std::string> overrides;  // the command line's --set, then sweep.set: applied to every run
};

// One run of the expanded sweep.
struct SweepRun {
  std::string folder;                      // "container.asymmetry=0.1_seed2", relative to the sweep dir
  std::vector<std::string> axisValues;     // one per axis
  std::uint64_t seed = 1;
  std::vector<std::string> overrides;      // --set arguments, solver.seed last
};

// Read the scene file's sweep block. extraOverrides (the command line's --set) are checked with each
// value. quick: apply the block's `quick:` sub-block (fewer seeds, shorter runs) on top. Throws
// SceneError (file:line) for any problem, before anything runs.
SweepSpec readSweepSpec(const std::string& scenePath, const std::vector<std::string>& extraOverrides = {},
                        bool quick = false);
SweepSpec readSweepSpecFromString(const std::string& text, const std::string& displayName,
                                  const std::vector<std::string>& extraOverrides = {}, bool quick = false);

// Cartesian product of the axes (first axis slowest) times the seeds (fastest).
std::vector<SweepRun> expandSweep(const SweepSpec& spec);

// "container.asymmetry=0.1": characters outside [A-Za-z0-9._=+-] become '_'.
std::string sweepFolderPart(const std::string& name, const std::string& value);

}  // namespace saw
