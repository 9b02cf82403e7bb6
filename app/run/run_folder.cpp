#include "app/run/run_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "render/io_error.h"
#include "render/write_faults.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool endsWith(const std::string& s, const char* e) {
  const std::size_t n = std::strlen(e);
  return s.size() >= n && s.compare(s.size() - n, n, e) == 0;
}

// Names that only a run writes. log.txt is not one: `sweep` writes it before it starts the run.
bool isRunFile(const std::string& name) {
  static const char* const exact[] = {"series.csv", "run.json", "checkpoint.bin", "movie.mp4", "q.png",
                                      "q.svg", "dx_cm.png", "dx_cm.svg", "trajectory", "particles_final.csv"};
  for (const char* e : exact)
    if (name == e) return true;
  if (endsWith(name, ".tmp")) return true;
  if (startsWith(name, "particles_") && endsWith(name, ".csv")) return true;
  if (startsWith(name, "snapshot_") && endsWith(name, ".png")) return true;
  return startsWith(name, "movie.part-") && endsWith(name, ".mp4");
}

bool processAlive(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

RunFolderLock::RunFolderLock(const std::string& dir, std::size_t reserveBytes)
    : path_((fs::path(dir) / "run.lock").string()) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create output folder " + dir + ": " + describeErrno(ec.value()));
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      // The pid line, then the reserve: newlines, which a reader of the pid skips.
      std::string text = std::to_string(getpid()) + "\n";
      pidBytes_ = text.size();
      text.append(reserveBytes, '\n');
      const bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
      const int err = errno;
      close(fd);
      if (!ok) {
        unlink(path_.c_str());
        throw IoError("cannot write " + path_ + ": " + describeErrno(err ? err : ENOSPC));
      }
      reserved_ = reserveBytes > 0;
      return;
    }
    if (errno != EEXIST) throw IoError("cannot create " + path_ + ": " + describeErrno(errno));
    long holder = 0;
    std::ifstream(path_) >> holder;
    if (processAlive(holder))
      throw RunFolderError(dir + " is in use by another sawtooth run (process " + std::to_string(holder) +
                           ", lock file " + path_ + "); wait for it to end, or use another --out folder");
    // The holder is gone (killed, or the machine restarted): its lock is stale.
    unlink(path_.c_str());
  }
  throw RunFolderError("cannot take " + path_ + ": another process keeps creating it");
}

RunFolderLock::~RunFolderLock() { unlink(path_.c_str()); }

void RunFolderLock::releaseReserve() {
  if (!reserved_) return;
  reserved_ = false;
  // A failure leaves the lock as it is: it still names its holder, only the spare room stays taken.
  const int rc = truncate(path_.c_str(), static_cast<off_t>(pidBytes_));
  (void)rc;
}

std::vector<std::string> runFilesIn(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (isRunFile(name)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void clearRunFiles(const std::string& dir) {
  for (const std::string& name : runFilesIn(dir)) {
    std::error_code ec;
    fs::remove_all(fs::path(dir) / name, ec);
    if (ec) throw RunFolderError("cannot remove " + (fs::path(dir) / name).string() + ": " + ec.message());
  }
}

}  // namespace saw
