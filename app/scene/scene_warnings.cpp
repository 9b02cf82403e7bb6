#include "app/scene/scene_warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "render/movie_sampling.h"
#include "sim/observables.h"

namespace saw {

namespace {

// q and Delta x_cm compare the densest (heavy) and the least dense (light) species: without one of each
// they are undefined, and written as NaN.
void warnHeavyLightUndefined(const Scene& scene, std::vector<std::string>& out) {
  std::vector<Real> densities;
  for (const Species& s : scene.species) densities.push_back(s.density);
  if (heavyAndLightSpecies(densities).defined()) return;
  std::string why = "the scene has one species";
  // The first two species that share the largest density, else the smallest.
  for (const Real d : {*std::max_element(densities.begin(), densities.end()),
                       *std::min_element(densities.begin(), densities.end())}) {
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < densities.size(); ++i)
      if (densities[i] == d) at.push_back(i);
    if (at.size() < 2) continue;
    char value[32];
    std::snprintf(value, sizeof value, "%g", d);
    auto named = [&](std::size_t i) { return "species[" + std::to_string(i) + "] (" + scene.species[i].name + ")"; };
    why = named(at[0]) + " and " + named(at[1]) + " have the same density, " + value + " kg/m^3";
    break;
  }
  out.push_back("species: q, q_exit and dx_cm are NaN in this run's series: they compare the densest (heavy) "
                "with the least dense (light) species, and " + why +
                (densities.size() > 1 ? "; give one species the largest and one the smallest species[].density"
                                      : std::string()));
}

}  // namespace

std::vector<std::string> sceneWarnings(const Scene& scene) {
  return sceneWarnings(scene, std::thread::hardware_concurrency());
}

int sampledDrivePhases(Real fps, Real driveFrequency) {
  if (!(driveFrequency > 0) || !(fps > 0)) return 1;
  const Real periodsPerFrame = driveFrequency / fps;
  for (int n = 1; n < kManyPhases; ++n) {
    const Real p = n * periodsPerFrame;
    if (std::abs(p - std::round(p)) <= 1e-9 * std::max<Real>(1, p)) return n;
  }
  return kManyPhases;
}

std::vector<std::string> sceneWarnings(const Scene& scene, unsigned cores) {
  std::vector<std::string> out;
  // A movie that sees the drive at fewer than 4 phases shows the cell jumping between a few positions
  // (fps dividing 2 f: every frame at phase 0 or pi) instead of shaking.
  if (scene.output.render && scene.output.movie && scene.drive.amplitude > 0) {
    const Real fps = movieFrameRate(scene), f = scene.drive.frequency;
    if (const int n = sampledDrivePhases(fps, f); n < 4) {
      char b[480];
      std::snprintf(b, sizeof b,
                    "output.fps = %g Hz samples the %g Hz drive at %d phase%s per period (output.slow_motion = %g "
                    "plays them at %g frames per second): the movie shows the cell jumping between a few "
                    "positions instead of shaking; use output.fps: auto (%g frames per drive period, slowed "
                    "down to %g frames per second) or output.fps of at least %g Hz with a matching output.slow_motion",
                    fps, f, n, n == 1 ? "" : "s", movieSlowMotion(scene), fps / movieSlowMotion(scene),
                    kMovieFramesPerDrivePeriod, kMoviePlaybackFps, kMovieFramesPerDrivePeriod * f);
      out.push_back(b);
    }
  }
  // More threads than cores: the team's threads take turns on the cores, so the run is slower than
  // with one thread per core (results are the same for every thread count).
  if (cores > 0 && scene.solver.threads > static_cast<int>(cores))
    out.push_back("solver.threads = " + std::to_string(scene.solver.threads) + " is more than the " +
                  std::to_string(cores) + " cores of this machine: threads will share cores and the run will be "
                  "slower than with solver.threads = " + std::to_string(cores) +
                  " (the results do not depend on the thread count)");
  warnHeavyLightUndefined(scene, out);
  return out;
}

}  // namespace saw
