// The command-line front ends of the renderer: render, plot, panel, compare. Each takes the arguments
// after the command name and returns 0 on success, 1 (compare only) when the images differ beyond the
// tolerance. Errors are thrown for main() to report and map to exit codes (app/main.cpp): UsageError
// on bad arguments, SceneError / ParticleCsvError / std::runtime_error naming the file and the reason
// when an input is missing or unreadable, IoError when an output cannot be written.
#pragma once

#include <string>
#include <vector>

namespace saw {

// sawtooth render STATE.csv --scene SCENE.yaml --out FILE.png [--width W] [--height H]
//     [--frame lab|container] [--time T] [--supersample N] [--no-caption] [--set key=value ...]
// The time defaults to the one in a particles_<t>.csv name (else 0); it sets the gates' state and, in
// the lab frame, the container offset X(t).
int runRenderCommand(const std::vector<std::string>& args);

// sawtooth plot SERIES.csv [MORE.csv ...] --y COLUMN [--x COLUMN] [--err COLUMN] --out FILE.png|svg|pdf
//     [--labels a,b,...] [--title T]
int runPlotCommand(const std::vector<std::string>& args);

// sawtooth panel A.png B.png ... --out FILE.png [--cols N] [--letters] [--gap PIXELS]
int runPanelCommand(const std::vector<std::string>& args);

// sawtooth compare A.png B.png [--tolerance N] [--threshold T] [--diff DIFF.png]
// N: bad pixels allowed (default 8); T: per-channel difference that counts (default 48).
int runCompareCommand(const std::vector<std::string>& args);

}  // namespace saw
