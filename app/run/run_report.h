// The run record of a finished `run` (app/run/run_record.h: resolved scene, version, seed, switches,
// steps, wall time, particle-steps per second, diagnostics maxima, exit status) and the human-readable
// derived quantities of `check` and `run`.
#pragma once

#include <string>
#include <vector>

#include "app/run/run_record.h"

#include "sim/scene.h"
#include "sim/world.h"

namespace saw {

class RunRenderer;
struct Restart;

struct RunReportInputs {
  const Scene* scene = nullptr;
  const World* world = nullptr;
  std::string resolvedJson, sceneHash;
  RunStatus status = RunStatus::Completed;
  std::string abortReason;
  int exitCode = 0;
  double wallSeconds = 0, settleWallSeconds = 0;
  long settleSteps = 0;
  const RunRenderer* renderer = nullptr;
  int checkpoints = 0;             // written by this process
  double checkpointSeconds = 0;    // wall time they took
  int resumes = 0;                 // earlier processes this run continues (--resume, --extend)
  bool duringSettling = false;     // it stopped before the drive started
  std::string writeError;          // the first output that could not be written, and why; empty if none
  const Restart* restart = nullptr;  // the checkpoint the run started from (initial_state.checkpoint), if any
  std::vector<RunProcessRecord> processes;  // every process of the run, this one last
  double cpuSeconds = 0;           // this process's CPU time
};

// One line for people: "completed", "interrupted during settling (SIGINT)", "aborted at t = ... s: ...",
// "write failed: cannot write ...". run.json's status_detail and the run's last line on stderr.
std::string runStatusDetail(const RunReportInputs& r, int signal);

RunRecord runRecordOf(const RunReportInputs& r);
// This process's rate (the last of r.processes): beads x its steps / its solver time.
double runParticleStepsPerSecond(const RunReportInputs& r);
std::string describeDerived(const Scene& scene, const World& world);

}  // namespace saw
