// `sawtooth bench` (usage in app/cli/command_usage.cpp): particle-steps per second and time per stage on
// the scene the LIGGGHTS peer deck measures, for N = 500, 1000, 2000, 4000.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.h"

namespace saw {

// The peer benchmark scene: 10 teeth, 43 cm, 6.6 mm gap, half steel / half plastic, Hertz with damping
// and friction, dt = 1e-5 s, E = 1e10 / 1e9 Pa, 15 Hz, 5 mm horizontal; taller cell for N = 4000.
Scene benchScene(int nBeads, Integrator integrator, Dimension dimension, int threads);

// Both throw UsageError for a bad command line (main exits with 2).
int runBenchCommand(const std::vector<std::string>& args);
// `sawtooth bench-render [--json]`: parses the options and runs render/render_bench.h's benchmark.
int runBenchRenderCommand(const std::vector<std::string>& args);

}  // namespace saw
