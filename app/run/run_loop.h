// The schedule of a run. The loop advances the world to the earliest time anything is due — a sample,
// an observer's next time, the end — lets every observer look at the state, and writes a checkpoint
// every checkpoint interval of wall time, at SIGINT / SIGTERM / SIGHUP, at a numerical abort (for a
// post-mortem) and at the end (for --extend). It never writes an output file itself.
//
// An output that cannot be written (an observer or the checkpoint throws IoError: a full disk, a
// read-only folder) stops the run like a signal: the loop tells onWriteFailure (which frees the space
// the run kept in reserve), writes a checkpoint to resume from, and still lets every observer finish
// its files; the status is then write_failed and writeError says which file and why.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/run/checkpoint_file.h"
#include "app/run/run_observer.h"
#include "sim/log_sink.h"

namespace saw {

class World;

struct RunLoopSettings {
  Real duration = 0;                 // run until this simulated time [s]
  Real sampleInterval = 0.01;        // series rows [s]
  double checkpointInterval = 60;    // wall seconds between periodic checkpoints; 0: none
  std::string checkpointPath;        // empty: no checkpoints
  std::string sceneHash;             // recorded in every checkpoint
  std::string sceneJson;             // the resolved scene, recorded in every checkpoint (for restarts)
  bool progressLines = true;         // a progress line every few seconds
  std::function<void(const std::string&)> progressSink;  // where they go; empty: stderr
  std::function<void()> onWriteFailure;  // called once, at the first write failure
};

struct RunOutcome {
  RunStatus status = RunStatus::Completed;  // completed | interrupted | aborted | write_failed
  int signal = 0;                    // the signal that stopped the run, 0 if none
  bool duringSettling = false;       // it stopped before the drive started (t < 0)
  std::string writeError;            // the first write failure ("cannot write FILE: CAUSE"), if any
  double wallSeconds = 0, settleWallSeconds = 0;  // including earlier processes of a resumed run
  long settleSteps = 0;
  std::vector<RunProcessRecord> processes;  // the earlier processes of a resumed run, then this one
  int checkpoints = 0;               // written by this process
  double checkpointSeconds = 0;      // wall time they took
  double cpuSeconds = 0;             // this process's CPU time (every thread), settling included
};

class RunLoop {
 public:
  // progress: fresh, or from a checkpoint (then every observer has been restored from it).
  RunLoop(World& world, std::vector<RunObserver*> observers, RunProgress progress, RunLoopSettings settings,
          LogSink log);
  RunOutcome run();
  const RunProgress& progress() const { return progress_; }

 private:
  void settle();
  void drive();
  Real nextTarget() const;
  void serveObservers();
  void checkpoint(RunStatus status);
  RunProcessRecord thisProcess() const;
  void maybeCheckpoint();
  void printProgress();
  double wallSoFar() const;
  bool stopRequested() const;
  void noteWriteFailure(const std::string& what);

  World& world_;
  std::vector<RunObserver*> observers_;
  RunProgress progress_;
  RunLoopSettings settings_;
  LogSink log_;
  RunOutcome outcome_;
  double startWall_ = 0, lastCheckpointWall_ = 0, lastProgressWall_ = 0, settledWall_ = 0;
  long startSteps_ = 0;    // the world's steps when this process began (a resumed run's are the checkpoint's)
  long settledSteps_ = 0;
  Real settledTime_ = 0;   // simulated time at which this process began driving
};

// Installs the handlers that turn SIGINT, SIGTERM and SIGHUP into a clean stop of a running loop, and
// ignores SIGPIPE (a closed stderr must not kill a run before its outputs are finished).
void installRunSignalHandlers();
// The signal received since installRunSignalHandlers, 0 if none.
int receivedRunSignal();

}  // namespace saw
