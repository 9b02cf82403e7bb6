#include "app/run/run_log.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "app/report/report_provenance.h"
#include "render/io_error.h"

namespace saw {
namespace {

bool sameFile(std::FILE* a, std::FILE* b) {
  struct stat sa {}, sb {};
  return fstat(fileno(a), &sa) == 0 && fstat(fileno(b), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

RunLog::RunLog(std::string path, bool quiet) : path_(std::move(path)), quiet_(quiet) {
  if (!path_.empty()) held_.push_back({"-- " + utcTimestampNow() + " process " + std::to_string(getpid()), false});
}

RunLog::~RunLog() {
  // A run that stops before its folder exists (bad input) leaves the lines where a folder already is.
  if (!file_ && !path_.empty() && !held_.empty()) {
    std::error_code ec;
    const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
    if (parent.empty() || std::filesystem::is_directory(parent, ec)) {
      try {
        open();
      } catch (const std::exception&) {
      }
    }
  }
  if (file_) std::fclose(file_);
}

void RunLog::open() {
  if (path_.empty() || file_) return;
  file_ = std::fopen(path_.c_str(), "a");
  if (!file_) throw IoError("cannot open the log " + path_ + ": " + std::strerror(errno));
  fileIsStderr_ = sameFile(file_, stderr);
  std::vector<Held> held;
  held.swap(held_);
  for (const Held& h : held)
    if (!(fileIsStderr_ && h.onStderr)) toFile(h.text);
}

void RunLog::toFile(const std::string& text) {
  std::fprintf(file_, "%s\n", text.c_str());
  std::fflush(file_);
}

void RunLog::line(const std::string& text, bool quietable) {
  const bool onStderr = !(quiet_ && quietable);
  if (onStderr) std::fprintf(stderr, "%s\n", text.c_str());
  if (path_.empty()) return;
  if (!file_) {
    held_.push_back({text, onStderr});
    return;
  }
  // When stderr is the log file itself (a sweep sends a child's stderr there), a line on stderr is in the log.
  if (!(fileIsStderr_ && onStderr)) toFile(text);
}

}  // namespace saw
