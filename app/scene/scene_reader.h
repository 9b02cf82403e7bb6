// The YAML scene reader: the only code that includes yaml-cpp. It starts from paperDefaultScene()
// (sim/scene.h holds the defaults), overlays the included files, then the scene file, then the --set
// overrides, validates everything and returns a plain SI Scene. Bad input throws SceneError
// (app/scene/scene_error.h) naming file:line:column, the key path, what was expected and what was found.
// Only regular files up to 4 MiB are read, documents and lists are bounded (app/scene/scene_input.h), and a
// scene asking for an absurd run (steps, movie frames, frame size, no beads) throws SceneLimitError
// (app/scene/scene_limits.h); docs/LIMITS.md lists the limits.
#pragma once

#include <string>
#include <vector>

#include "app/scene/scene_error.h"
#include "sim/scene.h"

namespace saw {

// Read a scene file. overrides are "key.path=value" strings from --set, applied after the file and
// validated like file content: "solver.dt=2e-6", "species[0].count=100", "species.steel.count=100",
// "drive.frequency=10 Hz", "output.snapshots=[0, 5 s]". Throws SceneError.
Scene readScene(const std::string& path, const std::vector<std::string>& overrides = {});

// The same for YAML text held in memory. displayName is used in messages and as the base for a
// relative `include:` (its parent folder; the working directory when it has none).
Scene readSceneFromString(const std::string& yamlText, const std::string& displayName,
                          const std::vector<std::string>& overrides = {});

// The fully resolved scene as a JSON object in SI, with the YAML key names and a fixed key order
// (for run.json and the scene hash). Sentinels are written as their YAML words ("rigid", "bead",
// "never", "middle", "auto", "none"), so the output is itself a valid scene file (JSON is YAML) and
// reading it back gives the same scene. Numbers are the shortest text that round-trips exactly.
// sourcePath is not included: the same scene read from two places hashes the same.
std::string resolvedSceneJson(const Scene& scene);

}  // namespace saw
