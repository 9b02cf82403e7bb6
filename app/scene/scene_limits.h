// Limits on the size of the work a scene asks for, checked after the scene is fully read (readScene,
// so that run, check, sweep and render all refuse the same scenes). A setting that would take longer
// than any machine runs, or more memory than any machine has, is refused with a message naming the
// setting, its value and the limit, instead of starting a run that cannot progress (solver.dt =
// 1e-300) or a movie of a billion frames. The values are far above any real use of the paper's
// scenes; docs/LIMITS.md lists them. Lifting one means changing its constant here and rebuilding.
#pragma once

#include <string>

#include "app/scene/scene_error.h"

namespace saw {

inline constexpr double kMaxSolverSteps = 1e11;     // (settle_time + duration) / dt
inline constexpr double kMaxMovieFrames = 1e6;      // duration x fps, when a movie is rendered
inline constexpr double kMaxGridCells = 2e8;        // the neighbour grid's cells (4 bytes each, 0.8 GB)
inline constexpr double kMaxSnapshots = 1e5;       // output.snapshots "every T": a CSV (and a PNG) each
inline constexpr double kMaxTrajectoryFrames = 1e6;  // duration / output.trajectory.every: a file per format each
inline constexpr int kMaxFrameSide = 8192;          // output.width, output.height, render --width/--height
inline constexpr long long kMaxFramePixels = 40'000'000;  // width x height (120 MB per RGB frame)
// The off-screen GL buffer, width x height x supersample^2: 640 MB of RGBA. A 40-megapixel frame at
// the default supersample 2 fits; at 4 the frame must be 10 megapixels or less.
inline constexpr long long kMaxSupersampledPixels = 160'000'000;

// A SceneError for a scene whose values are each valid but whose run is refused as too large.
// `check` prints it as its verdict.
struct SceneLimitError : SceneError {
  using SceneError::SceneError;
};

// Empty when a width x height frame drawn at the given supersampling is within kMaxFrameSide,
// kMaxFramePixels and kMaxSupersampledPixels, else what was expected.
std::string frameSizeProblem(long long width, long long height, long long supersample = 1);

namespace detail {
class SceneBuilder;
// Throws SceneLimitError, blaming the setting given last among those involved.
void checkSceneLimits(const SceneBuilder& b);
}  // namespace detail

}  // namespace saw
