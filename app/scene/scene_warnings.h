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

// How many distinct drive phases the movie's frames t_k = k / fps see: the smallest n >= 1 with
// n f / fps a whole number (to 1e-9), counted up to kManyPhases (returned when none is found, as
// for an fps incommensurate with f). 1 without a drive.
inline constexpr int kManyPhases = 64;
int sampledDrivePhases(Real fps, Real driveFrequency);

}  // namespace saw
