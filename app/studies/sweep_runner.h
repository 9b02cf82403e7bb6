// Running many `sawtooth run` child processes: up to N at once (fork and exec of this same binary, no
// shell), each appending its output to FOLDER/log.txt, with a progress line (runs done / total, ETA) on
// stderr. Children die with the parent (each gets SIGTERM when it dies, however it dies); a child that
// fails is named with its cause (numerical abort, killed by SIGKILL, ...) and its log's last error. A run
// whose folder holds run.json with status "completed" (and, when known, the expected
// scene hash) is reused, not redone; an interrupted, aborted or missing run is (re)started.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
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
  // Another program than the runner's executable (an absolute path; empty: the runner's), started in
  // workDir (empty: the runner's working directory). Such a run counts as completed when it exits 0;
  // what makes it done for runIsDone (its run.json) is then the caller's to write.
  std::string program = {};
  std::string workDir = {};
};

// The path of the running binary (readlink /proc/self/exe), for scripts. Child runs spawn
// "/proc/self/exe" itself, which names the running image even if the file is rebuilt meanwhile.
std::string selfExecutable();

// True when DIR/run.json says completed and (if expectedHash is set) carries that scene hash.
bool runIsDone(const ChildRun& run);

// Why a child run failed, from its wait status: its exit code (docs/EXIT_CODES.md) or the signal that
// killed it.
enum class ChildExitKind : int { BadInput, NumericalAbort, Output, Interrupted, Other, Count };
struct ChildExit {
  ChildExitKind kind = ChildExitKind::Other;
  std::string text;  // "numerical abort (exit 3)", "killed by SIGKILL (signal 9)", ...
};
ChildExit classifyChildExit(int wstatus);

struct RunnerResult {
  int total = 0, reused = 0, completed = 0, failed = 0;
  int failedBy[static_cast<int>(ChildExitKind::Count)] = {};  // failed runs by cause
  bool interrupted = false;  // the parent received SIGINT, SIGTERM or SIGHUP (signal) and stopped the runs
  int signal = 0;
  double wallSeconds = 0;
};

// The exit code of a command that ran children (docs/EXIT_CODES.md): 128 + the signal when it was
// interrupted; else, over the failed runs, 3 if one stopped at a numerical abort, 4 if one could not
// write an output, 2 for bad input, 130 if one was interrupted or killed by a signal, 70 otherwise;
// 0 when none failed.
int runnerExitCode(const RunnerResult& r);

// Called in the parent after each run that completed (not for reused ones), with its index in runs:
// what a study does as soon as a run's results exist (the sensitivity study records finished points).
using ChildCompleted = std::function<void(std::size_t)>;

// Run every run that is not done, at most jobs at once. Progress goes to progress (nullptr: quiet),
// prefixed by label. Returns when all have finished or after SIGINT/SIGTERM (children are stopped).
RunnerResult runChildren(const std::vector<ChildRun>& runs, int jobs, const std::string& executable,
                         std::FILE* progress, const std::string& label, const ChildCompleted& onCompleted = {});

// "1h02m", "5m07s", "12s".
std::string formatDuration(double seconds);

}  // namespace saw
