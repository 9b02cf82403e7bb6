// The renderer's particle state (render/particle_state.h) to and from the particle state file
// (app/run/particle_csv.h): `sawtooth render`, the regression fixtures.
#pragma once

#include <string>
#include <string_view>

#include "render/particle_state.h"
#include "sim/scene.h"

namespace saw {

// Species by the scene's names; radii from the file's radius column, else the species' diameters.
// Throws ParticleCsvError (file, line, column, expected, found) on any malformed or unknown content.
// The time is the file's t column (NaN in files without one).
ParticleState readParticleState(const std::string& path, const Scene& scene);
// The same from the file's text (name for messages).
ParticleState parseParticleState(std::string_view text, const std::string& name, const Scene& scene);
// Velocities written as zero; atomic (path.tmp, then rename).
void writeParticleState(const std::string& path, const ParticleState& state, const Scene& scene);

}  // namespace saw
