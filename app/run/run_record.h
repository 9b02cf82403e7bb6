// run.json as a typed record: one writer (writeRunRecord) and one reader (readRunRecord) for every
// program that makes or reads a run folder — `run`, `import liggghts`, the sweep runner and its
// aggregate, figures, validate, regress and `run --continue`. Its keys are a contract: a field is
// added, never renamed or removed. A Sawtooth run fills `solver`; a LIGGGHTS run imported from its dumps
// fills `imported`; both carry the identity and the status.
//
// Timing over several processes (a run continued with --resume or --extend): `steps`, `wall_time_s`
// and `settle_*` are of the whole run; `processes` lists each process in order with its own steps,
// wall time, solver time and particle-steps per second; `solver_time_s`, `stage_seconds` and
// `particle_steps_per_s` are the last process's (the figures `run` prints at its end).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run/run_status.h"

namespace saw {

struct RunModelRecord {  // the model switches the run used
  std::string frame, dimension, integrator, damping, knReading, gearC0;
  bool frictionKernel = false;  // tangential forces and rotation on (sim/forces.h ForceKernelChoice)
  bool clampAttractive = false;
};

struct RunRenderRecord {
  long frames = 0;
  double renderSeconds = 0, encodeSeconds = 0, outputSeconds = 0;
};

struct RunDiagnosticsRecord {  // end-of-run maxima (sim/diagnostics.h); NaN where none was measured
  double maxOverlapOverD = 0, minStepsPerCollision = 0, maxSpeed = 0, maxAbsEnergyResidual = 0;
  long neighbourBuilds = 0, inletInsertFailures = 0;
};

struct RunCountsRecord {  // beads at the end; exited_[left|right]_[heavy|light]
  long initial = 0, inside = 0, inserted = 0, pending = 0;
  long exited[2][2] = {{0, 0}, {0, 0}};  // [0 left, 1 right][0 heavy, 1 light]
};

struct RunContactRecord {  // one pair's stability at the expected impact speed
  std::string pair;
  double contactTime = 0, stepsPerCollision = 0, effModulus = 0, trueModulus = 0;
};

// What a Sawtooth run adds: how it ended, its model, timing, diagnostics and bead counts.
struct SolverRunRecord {
  std::string stateHash;          // of everything that decides the future (sim/sim_state.h)
  int exitCode = 0;               // docs/EXIT_CODES.md
  std::string abortReason;        // empty: none (null)
  std::string statusDetail;       // one line for people ("interrupted during settling at t = ... (SIGINT)")
  std::string writeError;         // the first output that could not be written, and why; empty: none
  // The checkpoint the run started from (initial_state.checkpoint) and every key it changed:
  // {checkpoint, time, changed: [{key, from, to}]}; null when it started from a scene (docs/RESTART.md).
  nlohmann::ordered_json restart;
  bool stoppedDuringSettling = false;
  RunModelRecord model;
  double timeSimulated = 0;       // since the drive started [s], never negative
  double settleTimeSimulated = 0; // how much of solver.settle_time was simulated [s]
  long steps = 0, settleSteps = 0;
  double wallSeconds = 0, settleWallSeconds = 0;  // the whole run, every process
  int checkpointsWritten = 0;     // by the last process
  double checkpointSeconds = 0;   // the wall time they took
  int continues = 0;              // earlier processes the last one continued
  double solverSeconds = 0;       // the last process's
  double particleStepsPerSecond = 0;  // the last process's
  double cpuSeconds = 0;          // the last process's CPU time, every thread (NaN in records without it)
  std::vector<std::pair<std::string, double>> stageSeconds;  // the last process's, kStageNames order
  std::optional<RunRenderRecord> render;
  RunDiagnosticsRecord diagnostics;
  RunCountsRecord counts;
  double impactSpeed = 0;
  std::vector<RunContactRecord> contacts;
  std::vector<RunProcessRecord> processes;  // every process, in order
};

// What an import of a LIGGGHTS run's dumps adds (app/interchange/liggghts_import.h).
struct ImportedRunRecord {
  std::string code = "LIGGGHTS", dumps;
  long files = 0, frames = 0, firstStep = 0, lastStep = 0;
  nlohmann::ordered_json exportNotes;  // the export's notes (liggghts_export.json), null without one
  double dt = 0, simulatedTime = 0;
  long beadsInitial = 0, beadsFinal = 0, exited = 0, exitedBetweenDumps = 0, inserted = 0;
  // With --scene-mismatch-ok: [{key, export, import}] of the keys in which the scene is not the export's;
  // null (not written) when the scenes agree.
  nlohmann::ordered_json sceneMismatch;
};

struct RunRecord {
  std::string program = "sawtooth", version, sceneName, sceneFile, sceneHash, commit;
  std::uint64_t seed = 0;
  RunStatus status = RunStatus::Completed;
  std::optional<SolverRunRecord> solver;
  std::optional<ImportedRunRecord> imported;
  nlohmann::ordered_json scene;  // the resolved scene (the text scene_hash is taken of)

  bool completed() const { return status == RunStatus::Completed; }
  double wallSeconds() const;  // solver->wallSeconds; NaN for an import
  // CPU seconds of the whole run: the one process's; NaN for a run of several processes (a resumed
  // run's earlier ones are not recorded), an import or a record without it.
  double cpuSeconds() const;
};

// The text of run.json. Numbers carry 10 significant digits (the precision of series.csv); NaN and
// infinities are null.
std::string runRecordJson(const RunRecord& r);
// DIR/run.json, written to a temporary name and renamed (render/io_error.h's IoError when it cannot be).
void writeRunRecord(const std::string& dir, const RunRecord& r);

// DIR/run.json; nothing when it is missing, not JSON (a run killed before writing it) or not a run
// record (no status word of RunStatus). Absent numbers read as NaN (0 for counts), absent text as "".
std::optional<RunRecord> readRunRecord(const std::string& dir);
std::optional<RunRecord> parseRunRecord(const std::string& text);

}  // namespace saw
