// Settings that are valid but probably not what the user wants, found before a run starts. Each
// warning is one line naming the key path; `check` prints them and `run` logs them. Errors (a run that
// cannot go ahead) are the scene reader's and the stability check's, not these.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.h"

namespace saw {

// Warnings for scene on this machine (for example solver.threads above the number of cores).
std::vector<std::string> sceneWarnings(const Scene& scene);

// The same check with the core count given (0: unknown, no warning), for tests.
std::vector<std::string> sceneWarnings(const Scene& scene, unsigned cores);

}  // namespace saw
