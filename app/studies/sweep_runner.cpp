#include "app/studies/sweep_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "app/run/json_file.h"

extern char** environ;

namespace saw {
namespace {

std::atomic<int> gStop{0};
extern "C" void onStopSignal(int sig) { gStop.store(sig); }

pid_t spawnChild(const ChildRun& run, const std::string& exe) {
  std::filesystem::create_directories(run.dir);
  // A stale report of an earlier, unfinished attempt must not survive into this one.
  std::error_code ec;
  std::filesystem::remove(run.dir + "/run.json", ec);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = run.dir + "/log.txt";
  // Appended to: the log of a continued run keeps the attempts before it (the run's --log names it too).
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> argvStore;
  argvStore.push_back(exe);
  argvStore.insert(argvStore.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv;
  for (std::string& a : argvStore) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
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

}  // namespace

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

std::string runStatus(const std::string& dir) { return jsonString(readJsonFileOrNull(dir + "/run.json"), {"status"}); }

bool runIsDone(const ChildRun& run) {
  const nlohmann::json j = readJsonFileOrNull(run.dir + "/run.json");
  if (jsonString(j, {"status"}) != "completed") return false;
  return run.expectedHash.empty() || jsonString(j, {"scene_hash"}) == run.expectedHash;
}

namespace {

using Clock = std::chrono::steady_clock;

// The state of one runChildren call: the runs still to start, the running children, the counts and the
// progress line.
class ChildPool {
 public:
  ChildPool(const std::vector<ChildRun>& runs, const std::string& exe, std::FILE* progress, const std::string& label)
      : runs_(runs), exe_(exe), progress_(progress), label_(label) {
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
        doneCost_ += r.cost;
        if (progress_) std::fprintf(progress_, "\n[%s] cannot start %s\n", label_.c_str(), r.dir.c_str());
      } else {
        running_[pid] = todo_[next_];
      }
      ++next_;
    }
  }

  void stopAll() {
    for (auto& [pid, i] : running_) kill(pid, SIGTERM);
  }

  // A child has exited: completed when it exited 0 and its run.json says so; a failure unless stopped.
  void finished(pid_t pid, int wstatus) {
    const ChildRun& r = runs_[running_[pid]];
    const bool ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 && runStatus(r.dir) == "completed";
    if (ok) ++res_.completed;
    else if (!gStop.load()) {
      ++res_.failed;
      if (progress_)
        std::fprintf(progress_, "%s[%s] run failed (exit %d): %s (see %s/log.txt)\n", tty_ ? "\n" : "",
                     label_.c_str(), WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus),
                     r.dir.c_str(), r.dir.c_str());
    }
    doneCost_ += r.cost;
    running_.erase(pid);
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
                         const std::string& label) {
  ChildPool pool(runs, exe, progress, label);
  gStop.store(0);
  auto oldInt = std::signal(SIGINT, onStopSignal);
  auto oldTerm = std::signal(SIGTERM, onStopSignal);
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
  std::signal(SIGINT, oldInt);
  std::signal(SIGTERM, oldTerm);
  res.wallSeconds = pool.elapsed();
  if (progress && pool.tty()) std::fprintf(progress, "\n");
  return res;
}

}  // namespace saw
