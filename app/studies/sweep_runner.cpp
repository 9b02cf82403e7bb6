#include "app/studies/sweep_runner.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "app/cli/exit_codes.h"
#include "app/run/run_record.h"

extern char** environ;

namespace saw {
namespace {

std::atomic<int> gStop{0};
extern "C" void onStopSignal(int sig) { gStop.store(sig); }

// Starts `exe run.args...` with stdout and stderr appended to run.dir/log.txt and stdin from /dev/null. The child
// asks the kernel for SIGTERM when the parent dies (PR_SET_PDEATHSIG), so no run outlives a sweep that
// was killed, even by SIGKILL: each stops as on SIGTERM, with valid outputs and its run.json. Between
// fork and exec only async-signal-safe calls: everything else is prepared before the fork.
pid_t spawnChild(const ChildRun& run, const std::string& exe) {
  std::error_code ec;
  std::filesystem::create_directories(run.dir, ec);
  // A stale report of an earlier, unfinished attempt must not survive into this one.
  std::filesystem::remove(run.dir + "/run.json", ec);
  const std::string log = run.dir + "/log.txt";
  const std::string program = run.program.empty() ? exe : run.program;
  std::vector<std::string> argvStore;
  argvStore.push_back(program);
  argvStore.insert(argvStore.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv;
  for (std::string& a : argvStore) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;  // the parent (or -1: fork failed)
  // Default dispositions first: a SIGTERM before exec (the parent died just now) must end the child,
  // not run the parent's handler. Then the death signal, and a parent that died before it was set.
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  signal(SIGHUP, SIG_DFL);
  signal(SIGPIPE, SIG_DFL);
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(exitForSignal(SIGTERM));
  // Appended to: the log of a continued run keeps the attempts before it (the run's --log names it too).
  const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out < 0 || in < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0 || dup2(in, 0) < 0) _exit(kExitCannotStart);
  if (!run.workDir.empty() && chdir(run.workDir.c_str()) != 0) _exit(kExitCannotStart);
  execve(program.c_str(), argv.data(), environ);
  _exit(kExitCannotStart);
}

// The last line of a child's log that reports an error, or "".
std::string lastErrorLine(const std::string& dir) {
  std::ifstream in(dir + "/log.txt", std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  std::istringstream lines(tail);
  std::string line, last;
  while (std::getline(lines, line))
    if (line.find("error: ") != std::string::npos) last = line;
  return last.size() > 300 ? last.substr(0, 300) + "..." : last;
}

// Simulated time reached by a running child: the t of the last complete line of its series.csv
// (series.csv.tmp while the run is writing it).
double lastSeriesTime(const std::string& dir) {
  std::ifstream in(dir + "/series.csv.tmp", std::ios::binary | std::ios::ate);
  if (!in) in.open(dir + "/series.csv", std::ios::binary | std::ios::ate);
  if (!in) return 0;
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const std::size_t end = tail.rfind('\n');
  if (end == std::string::npos || end == 0) return 0;
  const std::size_t begin = tail.rfind('\n', end - 1);
  const std::size_t first = begin == std::string::npos ? 0 : begin + 1;
  const std::string line = tail.substr(first, end - first);
  return std::atof(line.c_str());  // the header line gives 0
}

// Whether DIR/run.json says the run completed.
bool completedRun(const std::string& dir) {
  const std::optional<RunRecord> record = readRunRecord(dir);
  return record && record->completed();
}

}  // namespace

ChildExit classifyChildExit(int wstatus) {
  if (WIFSIGNALED(wstatus)) {
    const int sig = WTERMSIG(wstatus);
    const char* name = sigabbrev_np(sig);
    return {ChildExitKind::Interrupted, std::string("killed by ") + (name ? std::string("SIG") + name : "a signal") +
                                            " (signal " + std::to_string(sig) + ")"};
  }
  const int code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  const std::string exit = " (exit " + std::to_string(code) + ")";
  switch (code) {
    case kExitOk: return {ChildExitKind::Other, "exit 0 without a completed run.json"};
    case kExitBadInput: return {ChildExitKind::BadInput, exitCodeMeaning(code) + exit};
    case kExitNumericalAbort: return {ChildExitKind::NumericalAbort, exitCodeMeaning(code) + exit};
    case kExitOutputFailed: return {ChildExitKind::Output, exitCodeMeaning(code) + exit};
    case kExitCannotStart: return {ChildExitKind::Other, exitCodeMeaning(code) + exit};
    default: break;
  }
  if (const int sig = signalOfExit(code)) {
    const char* name = sigabbrev_np(sig);
    return {ChildExitKind::Interrupted, "interrupted by " + (name ? std::string("SIG") + name : std::string("a signal")) + exit};
  }
  return {ChildExitKind::Other, "exit " + std::to_string(code)};
}

int runnerExitCode(const RunnerResult& r) {
  if (r.interrupted) return exitForSignal(r.signal > 0 ? r.signal : SIGINT);
  if (r.failed == 0) return kExitOk;
  const auto any = [&](ChildExitKind k) { return r.failedBy[static_cast<int>(k)] > 0; };
  if (any(ChildExitKind::NumericalAbort)) return kExitNumericalAbort;
  if (any(ChildExitKind::Output)) return kExitOutputFailed;
  if (any(ChildExitKind::BadInput)) return kExitBadInput;
  if (any(ChildExitKind::Interrupted)) return exitForSignal(SIGINT);
  return kExitInternal;
}

std::string formatDuration(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%lds", t);
  return b;
}

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

bool runIsDone(const ChildRun& run) {
  const std::optional<RunRecord> record = readRunRecord(run.dir);
  return record && record->completed() && (run.expectedHash.empty() || record->sceneHash == run.expectedHash);
}

namespace {

using Clock = std::chrono::steady_clock;

// The state of one runChildren call: the runs still to start, the running children, the counts and the
// progress line.
class ChildPool {
 public:
  ChildPool(const std::vector<ChildRun>& runs, const std::string& exe, std::FILE* progress, const std::string& label,
            const ChildCompleted& onCompleted)
      : runs_(runs), exe_(exe), progress_(progress), label_(label), onCompleted_(onCompleted) {
    res_.total = static_cast<int>(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runIsDone(runs[i])) {
        ++res_.reused;
      } else {
        todo_.push_back(i);
        todoCost_ += runs[i].cost;
      }
    }
    tty_ = progress && isatty(fileno(progress));
    t0_ = Clock::now();
    lastLine_ = t0_ - std::chrono::hours(1);
  }

  bool finishedAll() const { return next_ >= todo_.size() && running_.empty(); }
  bool noneRunning() const { return running_.empty(); }
  bool owns(pid_t pid) const { return running_.count(pid) > 0; }
  bool tty() const { return tty_; }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  const RunnerResult& result() const { return res_; }

  // Starts runs up to the job limit, none after a stop signal.
  void startUpTo(int jobs) {
    while (!gStop.load() && next_ < todo_.size() && static_cast<int>(running_.size()) < std::max(jobs, 1)) {
      const ChildRun& r = runs_[todo_[next_]];
      const pid_t pid = spawnChild(r, exe_);
      if (pid < 0) {
        ++res_.failed;
        ++res_.failedBy[static_cast<int>(ChildExitKind::Other)];
        doneCost_ += r.cost;
        if (progress_)
          std::fprintf(progress_, "\n[%s] cannot start %s: %s\n", label_.c_str(), r.dir.c_str(),
                       std::strerror(errno));
      } else {
        running_[pid] = todo_[next_];
      }
      ++next_;
    }
  }

  void stopAll() {
    for (auto& [pid, i] : running_) kill(pid, SIGTERM);
  }

  // A child has exited: completed when it exited 0 and its run.json says so; a failure unless stopped,
  // counted by its cause and named with it.
  void finished(pid_t pid, int wstatus) {
    const std::size_t index = running_[pid];
    const ChildRun& r = runs_[index];
    const bool ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 &&
                    (!r.program.empty() || completedRun(r.dir));
    if (ok) ++res_.completed;
    else if (!gStop.load()) {
      ++res_.failed;
      const ChildExit cause = classifyChildExit(wstatus);
      ++res_.failedBy[static_cast<int>(cause.kind)];
      if (progress_) {
        const std::string why = lastErrorLine(r.dir);
        std::fprintf(progress_, "%s[%s] run failed: %s: %s%s%s (log: %s/log.txt)\n", tty_ ? "\n" : "",
                     label_.c_str(), r.dir.c_str(), cause.text.c_str(), why.empty() ? "" : "; ", why.c_str(),
                     r.dir.c_str());
      }
    }
    doneCost_ += r.cost;
    running_.erase(pid);
    if (ok && onCompleted_) onCompleted_(index);
  }

  // The progress line: at most once a second on a terminal, once a minute in a log, unless forced.
  void report(bool force) {
    if (!progress_) return;
    const auto now = Clock::now();
    if (!force && std::chrono::duration<double>(now - lastLine_).count() < (tty_ ? 1.0 : 60.0)) return;
    lastLine_ = now;
    const double el = std::chrono::duration<double>(now - t0_).count();
    // ETA from the work finished so far, counting the running runs by the simulated time they reached.
    double partial = 0;
    for (const auto& [pid, i] : running_)
      if (runs_[i].duration > 0)
        partial += runs_[i].cost * std::clamp(lastSeriesTime(runs_[i].dir) / runs_[i].duration, 0.0, 1.0);
    const double progressCost = doneCost_ + partial;
    const double eta = progressCost > 0 ? el * (todoCost_ - progressCost) / progressCost : -1;
    const int done = res_.reused + res_.completed + res_.failed;
    std::fprintf(progress_, "%s[%s] %d/%d runs done (%d reused, %d failed), %zu running, elapsed %s, ETA %s%s",
                 tty_ ? "\r" : "", label_.c_str(), done, res_.total, res_.reused, res_.failed, running_.size(),
                 formatDuration(el).c_str(), eta >= 0 ? formatDuration(eta).c_str() : "?",
                 tty_ ? "   " : "\n");
    std::fflush(progress_);
  }

 private:
  const std::vector<ChildRun>& runs_;
  const std::string& exe_;
  std::FILE* progress_;
  const std::string& label_;
  const ChildCompleted& onCompleted_;
  RunnerResult res_;
  std::vector<std::size_t> todo_;  // indices into runs_ of the runs that are not done
  std::size_t next_ = 0;           // todo_[next_] starts next
  double todoCost_ = 0, doneCost_ = 0;
  std::map<pid_t, std::size_t> running_;
  bool tty_ = false;
  Clock::time_point t0_, lastLine_;
};

}  // namespace

RunnerResult runChildren(const std::vector<ChildRun>& runs, int jobs, const std::string& exe, std::FILE* progress,
                         const std::string& label, const ChildCompleted& onCompleted) {
  ChildPool pool(runs, exe, progress, label, onCompleted);
  gStop.store(0);
  auto oldInt = std::signal(SIGINT, onStopSignal);
  auto oldTerm = std::signal(SIGTERM, onStopSignal);
  auto oldHup = std::signal(SIGHUP, onStopSignal);
  // A closed stderr (a pipe whose reader went away) must not kill the sweep before aggregate.csv.
  auto oldPipe = std::signal(SIGPIPE, SIG_IGN);
  bool reportNow = true;
  while (!pool.finishedAll()) {
    pool.startUpTo(jobs);
    if (reportNow) pool.report(true), reportNow = false;
    if (gStop.load()) pool.stopAll();
    if (pool.noneRunning()) break;
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, WNOHANG);
    if (pid > 0 && pool.owns(pid)) {
      pool.finished(pid, wstatus);
      reportNow = true;  // after the free slot is refilled, so the line counts the new run
      continue;
    }
    pool.report(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (reportNow) pool.report(true);
  RunnerResult res = pool.result();
  res.interrupted = gStop.load() != 0;
  res.signal = gStop.load();
  std::signal(SIGINT, oldInt);
  std::signal(SIGTERM, oldTerm);
  std::signal(SIGHUP, oldHup);
  std::signal(SIGPIPE, oldPipe);
  res.wallSeconds = pool.elapsed();
  if (progress && pool.tty()) std::fprintf(progress, "\n");
  return res;
}

}  // namespace saw
