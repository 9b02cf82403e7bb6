#include "app/sweep_runner.h"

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

#include "app/json_file.h"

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
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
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

RunnerResult runChildren(const std::vector<ChildRun>& runs, int jobs, const std::string& exe, std::FILE* progress,
                         const std::string& label) {
  RunnerResult res;
  res.total = static_cast<int>(runs.size());
  std::vector<std::size_t> todo;
  double todoCost = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runIsDone(runs[i])) {
      ++res.reused;
    } else {
      todo.push_back(i);
      todoCost += runs[i].cost;
    }
  }
  const bool tty = progress && isatty(fileno(progress));
  const auto t0 = std::chrono::steady_clock::now();
  auto lastLine = t0 - std::chrono::hours(1);
  double doneCost = 0;
  std::map<pid_t, std::size_t> running;
  std::map<pid_t, std::chrono::steady_clock::time_point> started;
  std::size_t next = 0;
  gStop.store(0);
  auto oldInt = std::signal(SIGINT, onStopSignal);
  auto oldTerm = std::signal(SIGTERM, onStopSignal);

  auto report = [&](bool force) {
    if (!progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && std::chrono::duration<double>(now - lastLine).count() < (tty ? 1.0 : 60.0)) return;
    lastLine = now;
    const double el = std::chrono::duration<double>(now - t0).count();
    // ETA from the work finished so far, counting the running runs by the simulated time they reached.
    double partial = 0;
    for (const auto& [pid, i] : running)
      if (runs[i].duration > 0)
        partial += runs[i].cost * std::clamp(lastSeriesTime(runs[i].dir) / runs[i].duration, 0.0, 1.0);
    const double progressCost = doneCost + partial;
    const double eta = progressCost > 0 ? el * (todoCost - progressCost) / progressCost : -1;
    const int done = res.reused + res.completed + res.failed;
    std::fprintf(progress, "%s[%s] %d/%d runs done (%d reused, %d failed), %zu running, elapsed %s, ETA %s%s",
                 tty ? "\r" : "", label.c_str(), done, res.total, res.reused, res.failed, running.size(),
                 formatDuration(el).c_str(), eta >= 0 ? formatDuration(eta).c_str() : "?",
                 tty ? "   " : "\n");
    std::fflush(progress);
  };

  bool reportNow = true;
  while ((next < todo.size() || !running.empty())) {
    // Start runs up to the job limit.
    while (!gStop.load() && next < todo.size() && static_cast<int>(running.size()) < std::max(jobs, 1)) {
      const ChildRun& r = runs[todo[next]];
      const pid_t pid = spawnChild(r, exe);
      if (pid < 0) {
        ++res.failed;
        doneCost += r.cost;
        if (progress) std::fprintf(progress, "\n[%s] cannot start %s\n", label.c_str(), r.dir.c_str());
      } else {
        running[pid] = todo[next];
        started[pid] = std::chrono::steady_clock::now();
      }
      ++next;
    }
    if (reportNow) report(true), reportNow = false;
    if (gStop.load()) {
      for (auto& [pid, i] : running) kill(pid, SIGTERM);
    }
    if (running.empty()) break;
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const ChildRun& r = runs[running[pid]];
      const bool ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 && runStatus(r.dir) == "completed";
      if (ok) ++res.completed;
      else if (!gStop.load()) {
        ++res.failed;
        if (progress)
          std::fprintf(progress, "%s[%s] run failed (exit %d): %s (see %s/log.txt)\n", tty ? "\n" : "",
                       label.c_str(), WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus),
                       r.dir.c_str(), r.dir.c_str());
      }
      doneCost += r.cost;
      running.erase(pid);
      started.erase(pid);
      reportNow = true;  // after the free slot is refilled, so the line counts the new run
      continue;
    }
    report(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (reportNow) report(true);
  res.interrupted = gStop.load() != 0;
  std::signal(SIGINT, oldInt);
  std::signal(SIGTERM, oldTerm);
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (progress && tty) std::fprintf(progress, "\n");
  return res;
}

}  // namespace saw
