// The checkpoint file: everything a run needs to continue exactly — the simulation state
// (sim/sim_state.h) and the run's own progress (samples so far, each output's progress) — under a
// header that says what wrote it. Layout (host byte order):
//
//   "SAWTOOTH-CHECKPOINT\n"  magic, 20 bytes
//   u32 format version       kCheckpointFormat; another version is refused
//   string program build     version and compiler; another build resumes with a warning (not exact)
//   string scene hash        of the resolved scene without solver.duration (so --extend matches)
//   f64 duration             solver.duration of the run that wrote it [s]
//   string status            running | interrupted | aborted | completed
//   string state             serializeState bytes
//   progress                 samples, loop counters, wall times, one progress record per output, the
//                            steps and times of each process so far
//   string scene             the resolved scene (JSON) it ran, for a restart that changes settings
//   u64 checksum             FNV-1a of every byte before it
//
// Everything after the format number is written, read and checked by the structs' visit() field lists
// (sim/state_archive.h). Formats before 4 (without the processes' timings, the scene, or the outputs'
// progress in the archive) are refused with a message that says so.
//
// Written as PATH.tmp and renamed, so a checkpoint on disk is always whole.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "app/run/run_status.h"
#include "sim/real.h"
#include "sim/sample.h"

namespace saw {

inline constexpr std::uint32_t kCheckpointFormat = 4;

struct RunProgress {
  std::vector<Sample> samples;                 // every sample so far (series.csv rows, plots, inset)
  long nextSample = 0;                         // index of the next sample time k * sample_interval
  long settleSteps = -1;                       // steps at the drive start; -1 while settling
  double wallSeconds = 0, settleWallSeconds = 0;  // wall time spent by earlier processes
  int resumes = 0;                             // how many earlier processes continued the run
  std::map<std::string, std::string> outputs;  // RunObserver::name() -> progress()
  std::vector<RunProcessRecord> processes;     // every process so far; the writer's own up to this point
  template <class A>
  void visit(A& a) {
    a.list(samples);
    a.value(nextSample); a.value(settleSteps); a.value(wallSeconds); a.value(settleWallSeconds); a.value(resumes);
    a.textMap(outputs);
    a.list(processes);
  }
};

struct Checkpoint {
  std::string build;       // programBuild() of the writer
  std::string sceneHash;   // checkpointSceneHash() of the scene it ran
  Real duration = 0;
  RunStatus status = RunStatus::Running;
  std::string state;       // serializeState bytes
  RunProgress progress;
  std::string sceneJson;   // resolvedSceneJson() of the scene it ran
  template <class A>
  void visit(A& a) {
    a.text(build); a.text(sceneHash); a.value(duration); a.value(status); a.text(state);
    progress.visit(a);
    a.text(sceneJson);
  }
};

// The program build a checkpoint records: version and compiler.
std::string programBuild();

void writeCheckpoint(const std::string& path, const Checkpoint& c);
// Throws CheckpointError saying whether the file is missing, truncated, damaged or of another format,
// and what to do.
Checkpoint readCheckpoint(const std::string& path);
// The same check of bytes already read (path only names them in messages).
Checkpoint parseCheckpoint(std::string_view bytes, const std::string& path);

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace saw
