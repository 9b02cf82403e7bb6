#include "app/scene/scene_limits.h"
#include "app/cli/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/scene/scene_reader_internal.h"
#include "render/movie_sampling.h"

namespace saw {

namespace {

std::string general(double v) { return printfNumber("%.3g", v); }

}  // namespace

std::string frameSizeProblem(long long width, long long height, long long supersample) {
  if (width > kMaxFrameSide || height > kMaxFrameSide)
    return "a frame of at most " + std::to_string(kMaxFrameSide) + " pixels per side";
  if (width * height > kMaxFramePixels)
    return "a frame of at most " + general(static_cast<double>(kMaxFramePixels)) + " pixels (width x height)";
  if (width * height * supersample * supersample > kMaxSupersampledPixels)
    return "at most " + general(static_cast<double>(kMaxSupersampledPixels)) +
           " pixels drawn (width x height x supersample^2); use a smaller --supersample";
  return {};
}

namespace detail {

void checkSceneLimits(const SceneBuilder& b) {
  const Scene& s = b.scene;
  auto refuse = [&](std::vector<std::string> candidates, const std::string& expected, const std::string& found,
                    const std::string& note) {
    const auto [path, at] = b.blame(candidates);
    throw SceneLimitError(at.file, at.line, at.column, path, expected, found, note);
  };

  // Something to simulate: the inlet recirculates beads that leave, it adds none.
  long long beads = 0;
  std::vector<std::string> counts{"species"};
  for (size_t i = 0; i < s.species.size(); ++i) {
    beads += s.species[i].count;
    counts.push_back("species[" + std::to_string(i) + "].count");
  }
  if (beads < 1)
    refuse(counts, "at least one bead (sum of species counts)", "0 beads",
           "a run without beads has no q, no series to plot and nothing to show");

  // Steps: at about 1 us of wall time per bead-step a run of 1e11 steps takes years.
  const double steps = (s.solver.settleTime + s.solver.duration) / s.solver.dt;
  if (!(steps <= kMaxSolverSteps))
    refuse({"solver.dt", "solver.duration", "solver.settle_time"},
           "at most " + general(kMaxSolverSteps) + " steps ((settle_time + duration) / dt)",
           general(steps) + " steps (dt = " + general(s.solver.dt) + " s)",
           "a step of the paper's scenes is about 1e-6 s; see docs/LIMITS.md");

  // The neighbour grid (sim/neighbour_list.cpp): cells of 1.2 largest diameters over the cell and a
  // diameter around it, and across the gap in a layered cell. Its offsets are an array of that size.
  const double dmax = largestDiameter(s);
  if (dmax > 0) {
    const double cut = 1.2 * dmax;
    const double nx = std::ceil((s.container.length() + 2 * dmax) / cut) + 2;
    const double ny = std::ceil((s.container.height + 2 * dmax) / cut) + 2;
    const double nz = layeredCell(s) ? std::max(1.0, std::floor(s.container.gap / cut)) : 1;
    if (!(nx * ny * nz <= kMaxGridCells))
      refuse({"container.teeth", "container.period", "container.height", "container.gap"},
             "a neighbour grid of at most " + general(kMaxGridCells) + " cells (1.2 largest diameters each)",
             general(nx) + " x " + general(ny) + " x " + general(nz) + " = " + general(nx * ny * nz) + " cells",
             "a cell this large in diameters needs more memory than its beads; see docs/LIMITS.md");
  }

  // Movie frames and their size, when a movie is made.
  if (s.output.render && s.output.movie) {
    const double frames = s.solver.duration * movieFrameRate(s);
    if (!(frames <= kMaxMovieFrames))
      refuse({"output.fps", "solver.duration"},
             "at most " + general(kMaxMovieFrames) + " movie frames (duration x fps)",
             general(frames) + " frames (fps = " + general(movieFrameRate(s)) + ")",
             "set output.movie: false to run without a movie; see docs/LIMITS.md");
  }
  if (s.output.render) {
    const std::string why = frameSizeProblem(s.output.width, s.output.height);
    if (!why.empty())
      refuse({"output.width", "output.height"}, why,
             std::to_string(s.output.width) + " x " + std::to_string(s.output.height),
             "see docs/LIMITS.md");
  }
}

}  // namespace detail

}  // namespace saw
