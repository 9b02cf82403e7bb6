#include "app/run_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "app/cli_args.h"
#include "app/output_files.h"
#include "app/run_report.h"
#include "app/scene_error.h"
#include "app/scene_reader.h"
#include "render/run_renderer.h"
#include "sim/drive.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace saw {
namespace {

std::atomic<int> gSignal{0};
extern "C" void onSignal(int sig) { gSignal.store(sig); }

LogSink stderrSink(bool quiet) {
  return [quiet](LogLevel level, std::string_view msg) {
    if (quiet && level == LogLevel::Info) return;
    const char* tag = level == LogLevel::Error ? "error: " : level == LogLevel::Warning ? "warning: " : "";
    std::fprintf(stderr, "%s%.*s\n", tag, static_cast<int>(msg.size()), msg.data());
  };
}

}  // namespace

int runRunCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  try {
    args = parseCliArgs(rawArgs, {"--out", "--set"}, {"--no-render", "--quiet"});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sawtooth run: %s\nusage: sawtooth run SCENE.yaml [--out DIR] [--set key=value]... "
                         "[--no-render] [--quiet]\n", e.what());
    return 2;
  }
  if (args.positional.size() != 1) {
    std::fprintf(stderr, "usage: sawtooth run SCENE.yaml [--out DIR] [--set key=value]... [--no-render] [--quiet]\n");
    return 2;
  }
  const bool quiet = args.has("--quiet");
  const LogSink log = stderrSink(quiet);
  // Validate everything before anything is written: bad input leaves no output folder behind.
  Scene scene;
  std::unique_ptr<World> world;
  try {
    scene = readScene(args.positional[0], args.all("--set"));
    if (args.has("--no-render")) scene.output.render = false;
    world = std::make_unique<World>(scene, InitialFill::RandomLattice, log);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const SimError& e) {
    std::fprintf(stderr, "error: %s: %s\n", args.positional[0].c_str(), e.what());
    return 2;
  }
  const StabilityReport& st = world->stability();
  if (st.refuse() && !scene.solver.allowUnresolved) {
    std::fprintf(stderr,
                 "error: %s: refusing to run: %s. Below %.0f steps per collision both integrators create "
                 "energy (physics.md §2.3); set solver.allow_unresolved: true to run anyway.\n",
                 args.positional[0].c_str(), st.describeWorst(scene.solver.dt).c_str(), kRefuseStepsPerCollision);
    return 2;
  }
  if (st.warn()) log(LogLevel::Warning, st.describeWorst(scene.solver.dt));

  const std::string outDir = args.value("--out", scene.output.dir.empty() ? "outputs/" + scene.name : scene.output.dir);
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) {
    std::fprintf(stderr, "error: cannot create output folder %s: %s\n", outDir.c_str(), ec.message().c_str());
    return 2;
  }
  const std::string resolved = resolvedSceneJson(scene);
  const std::string hash = sceneHashHex(resolved);
  if (!quiet) std::fprintf(stderr, "%s", describeDerived(scene, *world).c_str());

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  RunRenderer renderer(scene, outDir, hash, [&](const std::string& m) { log(LogLevel::Info, m); });
  SeriesWriter series(outDir + "/series.csv");
  std::vector<Sample> samples;
  std::vector<Real> snaps = scene.output.snapshots;
  std::sort(snaps.begin(), snaps.end());
  std::size_t nextSnap = 0;
  long nextSample = 0;
  const Real dt = scene.solver.dt, duration = scene.solver.duration;

  const auto wall0 = std::chrono::steady_clock::now();
  auto lastProgress = wall0;
  // Settling (t < 0): drive off, gates closed; not sampled and not in the movie.
  // In slices of kSliceSteps: one team of threads per slice (World::advanceTo), and a signal is noticed
  // within a slice.
  constexpr Real kSliceSteps = 2000;
  while (world->time() < -0.5 * dt && !world->aborted() && !gSignal.load())
    world->advanceTo(std::min<Real>(0, world->time() + kSliceSteps * dt));
  const long settleSteps = world->steps();
  const auto wallSettled = std::chrono::steady_clock::now();
  while (!world->aborted() && !gSignal.load()) {
    const Real t = world->time();
    if (t >= nextSample * scene.output.sampleInterval - 0.5 * dt) {
      samples.push_back(world->sample());
      series.write(samples.back());
      ++nextSample;
    }
    while (nextSnap < snaps.size() && t >= snaps[nextSnap] - 0.5 * dt) {
      writeFileAtomic(outDir + "/" + snapshotName("particles", snaps[nextSnap], ".csv"), particlesCsv(*world));
      renderer.snapshot(world->frame(samples), snaps[nextSnap]);
      ++nextSnap;
    }
    if (renderer.wantsFrame(t)) renderer.frame(world->frame(samples));
    if (t >= duration - 0.5 * dt) break;
    // Run up to the next time anything is due: a sample, a snapshot, a movie frame, the end. advanceTo
    // stops at the first step with t >= target - dt/2, the step at which the checks above fire; a target
    // within half a step (a frame slot between two steps) gets one step, as before.
    Real target = std::min({duration, nextSample * scene.output.sampleInterval, renderer.nextFrameTime(),
                            t + kSliceSteps * dt});
    if (nextSnap < snaps.size()) target = std::min(target, snaps[nextSnap]);
    const long stepsBefore = world->steps();
    world->advanceTo(target);
    if (world->steps() == stepsBefore) world->step();
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && std::chrono::duration<double>(now - lastProgress).count() > 5) {
      lastProgress = now;
      const double el = std::chrono::duration<double>(now - wallSettled).count();
      const double eta = t > 0 ? el * (duration - t) / t : 0;
      std::fprintf(stderr, "  t = %.3f / %.3f s   q = %.1f %%   %.2f M particle-steps/s   ETA %.0f s\n", t, duration,
                   samples.empty() ? 0.0 : samples.back().q,
                   world->particles().size() * (world->steps() - settleSteps) / std::max(el, 1e-9) / 1e6, eta);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  // Outputs stay valid whatever stopped the run: the last state and the series so far.
  if (!samples.empty() && samples.back().t < world->time() - 0.5 * dt && !world->aborted()) {
    samples.push_back(world->sample());
    series.write(samples.back());
  }
  series.finish();
  writeFileAtomic(outDir + "/particles_final.csv", particlesCsv(*world));
  renderer.finish(samples);
  const int sig = gSignal.load();
  const std::string status = world->aborted() ? "aborted" : sig ? "interrupted" : "completed";
  const int code = world->aborted() ? 3 : sig == SIGINT ? 130 : sig == SIGTERM ? 143 : 0;
  RunReportInputs rep{&scene, world.get(), resolved, hash, status, world->abortReason(), code, wall,
                      std::chrono::duration<double>(wallSettled - wall0).count(), settleSteps, &renderer};
  writeFileAtomic(outDir + "/run.json", runReportJson(rep));
  if (world->aborted()) {
    std::fprintf(stderr, "error: %s: run stopped at t = %.6g s: %s\n  outputs up to that time are in %s\n",
                 args.positional[0].c_str(), world->time(), world->abortReason().c_str(), outDir.c_str());
  } else if (!quiet) {
    std::fprintf(stderr, "%s: %s in %.1f s wall (%.2f M particle-steps/s); outputs in %s\n", scene.name.c_str(),
                 status.c_str(), wall, runParticleStepsPerSecond(rep) / 1e6, outDir.c_str());
  }
  return code;
}

}  // namespace saw
