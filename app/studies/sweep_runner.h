// Running many `sawtooth run` child processes: up to N at once (posix_spawn of this same binary, no
// shell), each appending its output to FOLDER/log.txt, with a progress line (runs done / total, ETA) on
// stderr. A run whose folder holds run.json with status "completed" (and, when known, the expected
// scene hash) is reused, not redone; an interrupted, aborted or missing run is (re)started.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace saw {

struct ChildRun {
  std::string dir;                 // output folder of the run
  std::vector<std::string> args;   // arguments after the program name: run SCENE --out DIR ...
  double cost = 1;                 // relative work (simulated seconds x beads) for the ETA
  std::string expectedHash;        // scene hash run.json must carry to count as done; empty: any
  double duration = 0;             // simulated seconds after settling: progress = last series.csv t / duration
  double steps = 0;                // (settle_time + duration) / dt, for a job's time limit
  std::size_t beads = 0;
  int threads = 1;                 // solver.threads, for a job's CPU count
};

// The path of the running binary (readlink /proc/self/exe), for scripts. Child runs spawn
// "/proc/self/exe" itself, which names the running image even if the file is rebuilt meanwhile.
std::string selfExecutable();

// status field of DIR/run.json ("completed", "aborted", ...); "" when there is none.
std::string runStatus(const std::string& dir);

// True when DIR/run.json says completed and (if expectedHash is set) carries that scene hash.
bool runIsDone(const ChildRun& run);

struct RunnerResult {
  int total = 0, reused = 0, completed = 0, failed = 0;
  bool interrupted = false;
  double wallSeconds = 0;
};

// Run every run that is not done, at most jobs at once. Progress goes to progress (nullptr: quiet),
// prefixed by label. Returns when all have finished or after SIGINT/SIGTERM (children are stopped).
RunnerResult runChildren(const std::vector<ChildRun>& runs, int jobs, const std::string& executable,
                         std::FILE* progress, const std::string& label);

// "1h02m", "5m07s", "12s".
std::string formatDuration(double seconds);

}  // namespace saw
