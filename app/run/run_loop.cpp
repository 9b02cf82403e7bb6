#include "app/run/run_loop.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>

#include "app/run/cpu_clock.h"
#include "render/io_error.h"
#include "sim/sim_state.h"
#include "sim/world.h"

namespace saw {
namespace {

std::atomic<int> gSignal{0};
extern "C" void onRunSignal(int sig) { gSignal.store(sig); }

// The world advances in slices of at most this many steps: a signal or a due checkpoint waits for the
// end of a slice, and each slice starts one team of threads (World::advanceTo).
constexpr Real kSliceSteps = 2000;

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void installRunSignalHandlers() {
  gSignal.store(0);
  std::signal(SIGINT, onRunSignal);
  std::signal(SIGTERM, onRunSignal);
  std::signal(SIGHUP, onRunSignal);
  std::signal(SIGPIPE, SIG_IGN);
}

int receivedRunSignal() { return gSignal.load(); }

RunLoop::RunLoop(World& world, std::vector<RunObserver*> observers, RunProgress progress, RunLoopSettings settings,
                 LogSink log)
    : world_(world), observers_(std::move(observers)), progress_(std::move(progress)),
      settings_(std::move(settings)), log_(std::move(log)) {}

double RunLoop::wallSoFar() const { return progress_.wallSeconds + (nowSeconds() - startWall_); }

bool RunLoop::stopRequested() const {
  return world_.aborted() || gSignal.load() != 0 || !outcome_.writeError.empty();
}

void RunLoop::noteWriteFailure(const std::string& what) {
  if (!outcome_.writeError.empty()) {
    if (log_) log_(LogLevel::Warning, what);
    return;
  }
  outcome_.writeError = what;
  if (settings_.onWriteFailure) settings_.onWriteFailure();
}

// This process's steps, wall and solver time so far. The rate counts the beads present now, as a fresh
// run's always has, over this process's steps only: a resumed run's earlier steps took no time here.
RunProcessRecord RunLoop::thisProcess() const {
  RunProcessRecord p;
  p.steps = world_.steps() - startSteps_;
  p.wallSeconds = nowSeconds() - startWall_;
  p.solverSeconds = world_.profile().total();
  p.particleStepsPerSecond =
      p.solverSeconds > 0 ? static_cast<double>(world_.particles().size()) * p.steps / p.solverSeconds : 0;
  return p;
}

RunOutcome RunLoop::run() {
  startWall_ = lastCheckpointWall_ = lastProgressWall_ = nowSeconds();
  const double startCpu = processCpuSeconds();
  startSteps_ = world_.steps();
  try {
    settle();
    drive();
  } catch (const IoError& e) {
    noteWriteFailure(e.what());
  }
  // Every way out writes a checkpoint first: completed (to --extend), interrupted (to --resume; also
  // after a write failure, once there is room again), aborted (the state at the abort, for a post-mortem).
  const Real dt = world_.scene().solver.dt;
  const int sig = gSignal.load();
  outcome_.signal = sig;
  outcome_.duringSettling = world_.time() < -0.5 * dt;
  const bool stoppedEarly = sig != 0 || !outcome_.writeError.empty();
  checkpoint(world_.aborted() ? RunStatus::Aborted : stoppedEarly ? RunStatus::Interrupted : RunStatus::Completed);
  // The outputs describe the last state reached: an interrupted run gets a last row there.
  if (!world_.aborted() && !progress_.samples.empty() && progress_.samples.back().t < world_.time() - 0.5 * dt)
    progress_.samples.push_back(world_.sample());
  const RunView view{world_, progress_.samples, !outcome_.writeError.empty()};
  // Each observer finishes its files even when another cannot.
  for (RunObserver* o : observers_) {
    try {
      o->finish(view);
    } catch (const IoError& e) {
      noteWriteFailure(e.what());
    }
  }
  outcome_.status = world_.aborted()                 ? RunStatus::Aborted
                    : !outcome_.writeError.empty()   ? RunStatus::WriteFailed
                    : sig                            ? RunStatus::Interrupted
                                                     : RunStatus::Completed;
  outcome_.wallSeconds = wallSoFar();
  outcome_.processes = progress_.processes;
  outcome_.processes.push_back(thisProcess());
  outcome_.settleWallSeconds = progress_.settleWallSeconds;
  outcome_.settleSteps = std::max(0L, progress_.settleSteps);
  outcome_.cpuSeconds = processCpuSeconds() - startCpu;
  return outcome_;
}

void RunLoop::settle() {
  // Settling (t < 0): drive off, gates closed; not sampled and not in the movie.
  const Real dt = world_.scene().solver.dt;
  while (world_.time() < -0.5 * dt && !stopRequested()) {
    maybeCheckpoint();
    world_.advanceTo(std::min<Real>(0, world_.time() + kSliceSteps * dt));
  }
  if (progress_.settleSteps < 0 && world_.time() >= -0.5 * dt) {
    progress_.settleSteps = world_.steps();
    progress_.settleWallSeconds = wallSoFar();
  }
  settledWall_ = nowSeconds();
  settledSteps_ = world_.steps();
  settledTime_ = std::max<Real>(0, world_.time());
}

void RunLoop::serveObservers() {
  const Real t = world_.time(), dt = world_.scene().solver.dt;
  if (t >= static_cast<Real>(progress_.nextSample) * settings_.sampleInterval - 0.5 * dt) {
    progress_.samples.push_back(world_.sample());
    ++progress_.nextSample;
  }
  const RunView view{world_, progress_.samples};
  for (RunObserver* o : observers_) o->onTime(view);
}

Real RunLoop::nextTarget() const {
  // Up to the next time anything is due: a sample, an observer, the end. advanceTo stops at the first
  // step with t >= target - dt/2, the step at which serveObservers fires.
  const Real dt = world_.scene().solver.dt;
  Real target = std::min({settings_.duration, static_cast<Real>(progress_.nextSample) * settings_.sampleInterval,
                          world_.time() + kSliceSteps * dt});
  for (const RunObserver* o : observers_) target = std::min(target, o->nextDueTime());
  return target;
}

void RunLoop::drive() {
  const Real dt = world_.scene().solver.dt;
  while (!stopRequested() && world_.time() >= -0.5 * dt) {
    serveObservers();
    if (world_.time() >= settings_.duration - 0.5 * dt) break;
    maybeCheckpoint();
    const long before = world_.steps();
    world_.advanceTo(nextTarget());
    // A target within half a step of now (a frame slot between two steps) still gets one step.
    if (world_.steps() == before && !world_.aborted()) world_.step();
    printProgress();
  }
}

void RunLoop::maybeCheckpoint() {
  if (settings_.checkpointInterval <= 0) return;
  if (nowSeconds() - lastCheckpointWall_ >= settings_.checkpointInterval) checkpoint(RunStatus::Running);
}

void RunLoop::checkpoint(RunStatus status) {
  if (settings_.checkpointPath.empty()) return;
  const double start = nowSeconds();
  const RunView view{world_, progress_.samples};
  for (RunObserver* o : observers_) {
    try {
      o->onCheckpoint(view);
    } catch (const IoError& e) {
      noteWriteFailure(e.what());
    }
  }
  Checkpoint c;
  c.build = programBuild();
  c.sceneHash = settings_.sceneHash;
  c.sceneJson = settings_.sceneJson;
  c.duration = settings_.duration;
  c.status = status;
  c.state = serializeState(world_.state());
  c.progress = progress_;
  c.progress.wallSeconds = wallSoFar();
  c.progress.processes.push_back(thisProcess());
  for (const RunObserver* o : observers_) c.progress.outputs[std::string(o->name())] = o->progress();
  try {
    writeCheckpoint(settings_.checkpointPath, c);
  } catch (const IoError& e) {
    // A checkpoint that cannot be written is a write failure like any other: the run stops (a full
    // disk would fail every output next) and the earlier checkpoint, if any, stays to resume from.
    noteWriteFailure(e.what());
  } catch (const std::exception& e) {
    // Anything else (no memory for the state's bytes) costs the ability to resume, not the run.
    if (log_) log_(LogLevel::Warning, std::string("checkpoint not written: ") + e.what());
  }
  ++outcome_.checkpoints;
  const double end = nowSeconds();
  outcome_.checkpointSeconds += end - start;
  lastCheckpointWall_ = end;
}

void RunLoop::printProgress() {
  if (!settings_.progressLines) return;
  const double now = nowSeconds();
  if (now - lastProgressWall_ <= 5) return;
  lastProgressWall_ = now;
  const Real t = world_.time(), duration = settings_.duration;
  const double el = now - settledWall_;
  const double eta = t > settledTime_ ? el * (duration - t) / (t - settledTime_) : 0;
  char line[160];
  std::snprintf(line, sizeof line, "  t = %.3f / %.3f s   q = %.1f %%   %.2f M particle-steps/s   ETA %.0f s", t, duration,
                progress_.samples.empty() ? 0.0 : progress_.samples.back().q,
                world_.particles().size() * (world_.steps() - settledSteps_) / std::max(el, 1e-9) / 1e6, eta);
  if (settings_.progressSink) settings_.progressSink(line);
  else std::fprintf(stderr, "%s\n", line);
}

}  // namespace saw
