#include "app/run/run_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "app/run/checkpoint_file.h"
#include "app/run/exit_log_observer.h"
#include "app/run/field_observer.h"
#include "app/cli/cli_args.h"
#include "app/cli/command_usage.h"
#include "app/cli/exit_codes.h"
#include "app/run/initial_state.h"
#include "app/run/movie_observer.h"
#include "app/run/output_files.h"
#include "app/run/restart_state.h"
#include "app/run/json_file.h"
#include "app/run/run_folder.h"
#include "app/run/run_log.h"
#include "app/run/run_loop.h"
#include "app/run/run_record.h"
#include "app/run/run_report.h"
#include "app/scene/enum_names.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "app/scene/scene_warnings.h"
#include "app/run/series_observer.h"
#include "app/run/snapshot_observer.h"
#include "app/trajectory/trajectory_observers.h"
#include "app/scene/units.h"
#include "render/io_error.h"
#include "render/run_renderer.h"
#include "sim/sim_error.h"
#include "sim/sim_state.h"
#include "sim/world.h"

namespace saw {
namespace {

// Every error line of a run starts so, on stderr and in the run's log.
const std::string kRunError = errorPrefix("run");


// What the user asked for: a fresh run, or one that continues from the folder's checkpoint.
enum class Mode { Fresh, Resume, Extend };

struct RunRequest {
  Mode mode = Mode::Fresh;
  std::string scenePath, outDir, logPath;
  std::vector<std::string> sets;
  Real extendBy = 0;
  bool noRender = false, quiet = false, force = false;
  bool continueIfPossible = false;  // --continue: what a job script needs, so that resubmitting is safe
  bool finishedAlready = false;     // --continue found this very run completed in the folder: nothing to do
};

LogSink runLogSink(RunLog& runLog) {
  return [&runLog](LogLevel level, std::string_view msg) {
    const std::string tag = level == LogLevel::Error ? kRunError : level == LogLevel::Warning ? "warning: " : "";
    runLog.line(tag + std::string(msg), level == LogLevel::Info);
  };
}

// --extend takes two values (DURATION DIR), which the generic splitter does not express: take them out
// first.
RunRequest parseRequest(std::vector<std::string> raw) {
  RunRequest r;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (raw[k] != "--extend") continue;
    if (k + 2 >= raw.size()) throw std::invalid_argument("--extend needs a duration and a run folder (--extend 30s DIR)");
    try {
      r.extendBy = parseQuantity(raw[k + 1], Quantity::Time);
    } catch (const QuantityError& e) {
      throw std::invalid_argument(std::string("--extend: ") + e.what());
    }
    if (!(r.extendBy > 0)) throw std::invalid_argument("--extend: the duration must be > 0, found '" + raw[k + 1] + "'");
    r.outDir = raw[k + 2];
    r.mode = Mode::Extend;
    raw.erase(raw.begin() + static_cast<long>(k), raw.begin() + static_cast<long>(k) + 3);
    break;
  }
  const CliArgs args =
      parseCliArgs(raw, {"--out", "--set", "--resume", "--log"}, {"--no-render", "--quiet", "--force", "--continue"});
  if (args.positional.size() != 1) throw std::invalid_argument("expected one scene file");
  r.scenePath = args.positional[0];
  r.sets = args.all("--set");
  r.noRender = args.has("--no-render");
  r.quiet = args.has("--quiet");
  r.force = args.has("--force");
  r.continueIfPossible = args.has("--continue");
  r.logPath = args.value("--log", "");
  if (args.options.count("--log") && r.logPath.empty()) throw std::invalid_argument("--log needs a file name");
  const bool resume = !args.all("--resume").empty();
  if (resume && r.mode == Mode::Extend) throw std::invalid_argument("--resume and --extend exclude each other");
  if (resume) {
    r.mode = Mode::Resume;
    r.outDir = args.value("--resume", "");
  }
  if (r.mode != Mode::Fresh && (!args.all("--out").empty() || r.force || r.continueIfPossible))
    throw std::invalid_argument("--resume and --extend take the run folder; --out and --force do not apply");
  if (r.mode == Mode::Fresh) r.outDir = args.value("--out", "");
  if (r.continueIfPossible && r.outDir.empty()) throw std::invalid_argument("--continue needs --out DIR");
  return r;
}

// The hash a checkpoint is matched by: the resolved scene without the keys that may change between a
// run and its continuation (its duration, for --extend, and the snapshot times that follow from it;
// the checkpoint interval).
std::string checkpointSceneHash(const Scene& scene) {
  Scene s = scene;
  s.solver.duration = 0;
  s.output.checkpointInterval = 0;
  s.output.snapshots.clear();  // follows the duration (`end`, `every`); SnapshotObserver resumes by time
  return sceneHashHex(resolvedSceneJson(s));
}

// The checkpoint that --resume / --extend continue from, checked against the scene and the request.
Checkpoint continuation(const RunRequest& req, Scene& scene) {
  const std::string path = req.outDir + "/checkpoint.bin";
  if (!std::filesystem::exists(path))
    throw CheckpointError(req.outDir + " holds no checkpoint.bin to continue from; start the run with --out " +
                          req.outDir + " (and --force if the folder holds an older run)");
  Checkpoint c = readCheckpoint(path);
  if (c.sceneHash != checkpointSceneHash(scene))
    throw CheckpointError(path + " is the checkpoint of another scene or other settings (scene hash " + c.sceneHash +
                          ", this scene and its --set options give " + checkpointSceneHash(scene) +
                          "): continue it with the scene file and --set options it was started with");
  if (c.status == RunStatus::Aborted)
    throw CheckpointError(path + " holds the state at a numerical abort (kept for a post-mortem), which would only "
                          "abort again: change the settings the abort message names and start again with --force");
  if (req.mode == Mode::Resume && c.status == RunStatus::Completed)
    throw CheckpointError(req.outDir + " holds a completed run: continue it for longer with --extend DURATION " +
                          req.outDir);
  if (req.mode == Mode::Extend && c.status != RunStatus::Completed)
    throw CheckpointError(req.outDir + " holds an unfinished run (" + nameOf(c.status) + "): finish it first with --resume " +
                          req.outDir);
  scene.solver.duration = req.mode == Mode::Extend ? c.duration + req.extendBy : c.duration;
  return c;
}

// --continue: nothing to do when the folder holds this very run completed (its run.json says so, with
// this scene's hash); resume the folder's checkpoint when it is an unfinished run of this scene;
// otherwise (none, another scene or settings, an aborted run) start afresh, replacing the run files.
void chooseContinuation(RunRequest& req, const Scene& scene, const LogSink& log) {
  const std::optional<RunRecord> record = readRunRecord(req.outDir);
  const std::string hash = sceneHashHex(resolvedSceneJson(scene));
  if (record && record->completed() && record->sceneHash == hash) {
    req.finishedAlready = true;
    log(LogLevel::Info, req.outDir + " holds this run completed (scene hash " + hash + "): nothing to do");
    return;
  }
  if (std::filesystem::exists(req.outDir + "/checkpoint.bin")) {
    RunRequest resume = req;
    resume.mode = Mode::Resume;
    try {
      Scene probe = scene;
      continuation(resume, probe);
      req.mode = Mode::Resume;
      log(LogLevel::Info, "continuing the run in " + req.outDir + " from its checkpoint");
      return;
    } catch (const CheckpointError& e) {
      log(LogLevel::Info, std::string("starting afresh: ") + e.what());
    }
  }
  req.force = true;
}

// A fresh run into a folder that holds another run's outputs would leave a mix of both. The folder may
// hold this very run (its run.json has this scene's hash): then say how far it got and how to go on.
void claimFolder(const RunRequest& req, const std::string& outDir, const Scene& scene) {
  const std::vector<std::string> files = runFilesIn(outDir);
  if (files.empty()) return;
  if (req.force) {
    clearRunFiles(outDir);
    return;
  }
  const std::optional<RunRecord> record = readRunRecord(outDir);
  if (record && record->sceneHash == sceneHashHex(resolvedSceneJson(scene))) {
    if (record->completed())
      throw RunFolderError(outDir + " holds this run, completed (the same scene and --set options): run it for "
                           "longer with --extend DURATION " + outDir + ", or run it again with --force");
    throw RunFolderError(outDir + " holds this run, " + nameOf(record->status) + ": continue it with --resume " +
                         outDir + ", or start it again with --force");
  }
  std::string list;
  for (std::size_t k = 0; k < files.size() && k < 4; ++k) list += (k ? ", " : "") + files[k];
  if (files.size() > 4) list += ", ...";
  throw RunFolderError(outDir + " holds the outputs of another run (" + list + "): continue it with --resume " + outDir +
                       " (or --extend DURATION " + outDir + "), replace it with --force, or choose another --out");
}

// The space a run keeps in reserve in its lock file, freed when an output cannot be written (a full
// disk) so that the files still open can be finished and run.json can say what happened (a run.json
// is a few kB).
constexpr std::size_t kRunReserveBytes = 64 * 1024;

int refuseUnresolved(const std::string& scenePath, const Scene& scene, const World& world, RunLog& runLog) {
  char below[32];
  std::snprintf(below, sizeof below, "%.0f", kRefuseStepsPerCollision);
  runLog.line(kRunError + scenePath + ": refusing to run: " + world.stability().describeWorst(scene.solver.dt) +
                  ". Below " + below + " steps per collision both integrators create energy (docs/MODEL.md §2.3); "
                  "set solver.allow_unresolved: true to run anyway.",
              false);
  return kExitBadInput;
}

// docs/EXIT_CODES.md: a numerical abort first (the outputs up to it are valid, the settings are not),
// then an output that could not be written, then the signal that stopped the run.
int exitCodeOf(const RunOutcome& o, bool aborted) {
  if (aborted) return kExitNumericalAbort;
  if (!o.writeError.empty()) return kExitOutputFailed;
  return o.signal ? exitForSignal(o.signal) : kExitOk;
}


// Stage 1: the scene and the world it starts from (fresh, or the folder's checkpoint). Everything is
// validated before anything is written: bad input leaves no output folder behind. Throws on bad input.
std::optional<Checkpoint> prepareWorld(RunRequest& req, const LogSink& log, Scene& scene,
                                       std::unique_ptr<World>& world, std::optional<Restart>& restart) {
  scene = readScene(req.scenePath, req.sets);
  if (req.noRender) scene.output.render = false;
  if (req.continueIfPossible) chooseContinuation(req, scene, log);
  if (req.finishedAlready) return std::nullopt;
  if (req.mode == Mode::Fresh && !scene.initialState.checkpoint.empty()) {
    restart.emplace();
    world = restartWorld(scene, log, *restart);
    return std::nullopt;
  }
  if (req.mode == Mode::Fresh) {
    world = makeInitialWorld(scene, log);
    return std::nullopt;
  }
  Checkpoint resumed = continuation(req, scene);
  if (resumed.build != programBuild())
    log(LogLevel::Warning, "the checkpoint was written by " + resumed.build + ", this is " + programBuild() +
                               ": the continuation is valid but not bit-identical to an uninterrupted run");
  world = std::make_unique<World>(scene, deserializeState(resumed.state), log);
  return resumed;
}

// Each output continues from the progress the checkpoint saved for it.
void restoreOutputs(const std::vector<RunObserver*>& observers, const RunProgress& progress) {
  for (RunObserver* o : observers) {
    const auto it = progress.outputs.find(std::string(o->name()));
    if (it != progress.outputs.end()) o->restore(it->second);
  }
}

RunLoopSettings loopSettings(const Scene& scene, const std::string& outDir, RunLog& runLog) {
  RunLoopSettings settings;
  settings.duration = scene.solver.duration;
  settings.sampleInterval = scene.output.sampleInterval;
  settings.checkpointInterval = scene.output.checkpointInterval;
  settings.checkpointPath = outDir + "/checkpoint.bin";
  settings.sceneHash = checkpointSceneHash(scene);
  settings.sceneJson = resolvedSceneJson(scene);
  settings.progressSink = [&runLog](const std::string& line) { runLog.line(line, true); };
  return settings;
}

// "12.3 s wall (38.21 M particle-steps/s)"; a continued run names this process's wall time and rate and
// the whole run's wall time: "4.1 s wall, 12.3 s in all over 2 processes (38.21 M particle-steps/s)".
std::string processTimingText(const RunReportInputs& rep) {
  const RunProcessRecord now = rep.processes.empty() ? RunProcessRecord{} : rep.processes.back();
  char b[160];
  if (rep.processes.size() <= 1)
    std::snprintf(b, sizeof b, "%.1f s wall (%.2f M particle-steps/s)", rep.wallSeconds,
                  now.particleStepsPerSecond / 1e6);
  else
    std::snprintf(b, sizeof b, "%.1f s wall, %.1f s in all over %zu processes (%.2f M particle-steps/s)",
                  now.wallSeconds, rep.wallSeconds, rep.processes.size(), now.particleStepsPerSecond / 1e6);
  return b;
}

// The last stage: run.json and the one-line verdict (stderr and the --log file). Returns the exit code:
// rep's, or 4 when run.json itself cannot be written.
int reportRun(const RunReportInputs& rep, const RunRequest& req, const std::string& outDir, RunLog& runLog,
              int signal) {
  std::string reportError;
  try {
    writeRunRecord(outDir, runRecordOf(rep));
  } catch (const IoError& e) {
    reportError = e.what();
  }
  const World& world = *rep.world;
  char b[4096];
  if (world.aborted()) {
    std::snprintf(b, sizeof b, "%s%s: run stopped at t = %.6g s: %s\n  outputs up to that time are in %s",
                  kRunError.c_str(), req.scenePath.c_str(), world.time(), world.abortReason().c_str(), outDir.c_str());
    runLog.line(b, false);
  } else if (!rep.writeError.empty()) {
    std::snprintf(b, sizeof b, "%s%s\n  the run stopped at t = %.6g s%s; the outputs completed before are in %s%s",
                  kRunError.c_str(), rep.writeError.c_str(), world.time(), rep.duringSettling ? " (settling)" : "", outDir.c_str(),
                  reportError.empty() ? " and run.json records the failure" : "");
    runLog.line(b, false);
  } else {
    std::snprintf(b, sizeof b, "%s: %s in %s; outputs in %s", rep.scene->name.c_str(),
                  runStatusDetail(rep, signal).c_str(), processTimingText(rep).c_str(), outDir.c_str());
    runLog.line(b, /*quietable=*/signal == 0);  // a stopped run says so even under --quiet
  }
  if (reportError.empty()) return rep.exitCode;
  std::fprintf(stderr, "%s%s (the run's report)\n", kRunError.c_str(), reportError.c_str());
  return kExitOutputFailed;
}

}  // namespace

int runRunCommand(const std::vector<std::string>& rawArgs) {
  RunRequest req;
  try {
    req = parseRequest(rawArgs);
  } catch (const std::exception& e) {
    return usageError("run", e.what());
  }
  // From the start: a signal while the scene is read or the beads are placed is kept, and the run
  // stops at its first step with valid outputs, rather than dying with none.
  installRunSignalHandlers();
  RunLog runLog(req.logPath, req.quiet);
  const LogSink log = runLogSink(runLog);
  Scene scene;
  std::unique_ptr<World> world;
  std::optional<Checkpoint> resumed;
  std::optional<Restart> restart;
  try {
    resumed = prepareWorld(req, log, scene, world, restart);
  } catch (const SceneError& e) {
    runLog.line(kRunError + e.what(), false);
    return kExitBadInput;
  } catch (const CheckpointError& e) {
    runLog.line(kRunError + e.what(), false);
    return kExitBadInput;
  } catch (const SimError& e) {
    runLog.line(kRunError + req.scenePath + ": " + e.what(), false);
    return kExitBadInput;
  }
  if (req.finishedAlready) return kExitOk;
  if (world->stability().refuse() && !scene.solver.allowUnresolved)
    return refuseUnresolved(req.scenePath, scene, *world, runLog);
  if (world->stability().warn()) log(LogLevel::Warning, world->stability().describeWorst(scene.solver.dt));
  for (const std::string& w : sceneWarnings(scene)) log(LogLevel::Warning, w);

  // Stage 2: the folder, owned for the run's lifetime.
  const std::string outDir =
      !req.outDir.empty() ? req.outDir : scene.output.dir.empty() ? "outputs/" + scene.name : scene.output.dir;
  std::unique_ptr<RunFolderLock> lock;
  try {
    lock = std::make_unique<RunFolderLock>(outDir, kRunReserveBytes);
    if (req.mode == Mode::Fresh) claimFolder(req, outDir, scene);
  } catch (const RunFolderError& e) {
    runLog.line(kRunError + e.what(), false);
    return kExitBadInput;
  }
  runLog.open();
  const std::string resolved = resolvedSceneJson(scene);
  const std::string hash = sceneHashHex(resolved);
  if (!req.quiet || !req.logPath.empty()) {
    std::string derived = describeDerived(scene, *world);
    if (!derived.empty() && derived.back() == '\n') derived.pop_back();
    runLog.line(derived, true);
  }

  // Stage 3: the outputs, as observers of the run loop's schedule.
  RunRenderer renderer(scene, outDir, hash, [&](const std::string& m) { log(LogLevel::Info, m); });
  SeriesObserver series(outDir);
  SnapshotObserver snapshots(outDir, scene.output.snapshots, scene.solver.dt, &renderer);
  MovieObserver movie(renderer);
  const std::vector<std::unique_ptr<RunObserver>> trajectory = makeTrajectoryObservers(scene, outDir);
  std::vector<RunObserver*> observers{&series, &snapshots, &movie};
  for (const auto& o : trajectory) observers.push_back(o.get());
  std::optional<FieldObserver> fields;
  if (scene.output.fields.every > 0) observers.push_back(&fields.emplace(scene, outDir));
  std::optional<ExitLogObserver> exits;
  if (sceneHasExits(scene)) observers.push_back(&exits.emplace(outDir, scene));
  RunProgress progress;
  if (resumed) {
    progress = resumed->progress;
    ++progress.resumes;
    try {
      restoreOutputs(observers, progress);
    } catch (const std::exception& e) {
      runLog.line(kRunError + outDir + "/checkpoint.bin: the outputs' progress does not fit this scene: " + e.what(),
                  false);
      return kExitBadInput;
    }
  }
  if (restart) {
    // The samples so far carry over; every output starts at the restart time.
    progress = restart->progress;
    for (RunObserver* o : observers) o->startAt(restart->time);
    runLog.line(describeRestart(*restart), true);
  }

  // Stage 4: the run, then its report.
  RunLoopSettings settings = loopSettings(scene, outDir, runLog);
  settings.onWriteFailure = [&lock] { lock->releaseReserve(); };
  RunLoop loop(*world, observers, std::move(progress), std::move(settings), log);
  const RunOutcome out = loop.run();
  const int code = exitCodeOf(out, world->aborted());
  const RunReportInputs rep{&scene, world.get(), resolved, hash, out.status, world->abortReason(), code,
                            out.wallSeconds, out.settleWallSeconds, out.settleSteps, &renderer, out.checkpoints,
                            out.checkpointSeconds, loop.progress().resumes, out.duringSettling, out.writeError,
                            restart ? &*restart : nullptr, out.processes, out.cpuSeconds};
  lock->releaseReserve();
  return reportRun(rep, req, outDir, runLog, out.signal);
}

}  // namespace saw
