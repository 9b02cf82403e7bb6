// A run owns its output folder. While it runs it holds `run.lock` (its pid, created atomically), so a
// second run into the same folder refuses and names the holder; the lock of a process that no longer
// exists is taken over. A fresh run refuses a folder that holds another run's files unless the user
// asks to continue it (--resume, --extend) or to replace it (--force, which removes only the files a
// run writes, never anything else).
//
// The lock file also keeps space in reserve: its pid line is followed by reserveBytes of padding, so a
// run that fills the disk can free them (releaseReserve) and still finish its open files and run.json.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace saw {

struct RunFolderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class RunFolderLock {
 public:
  // Creates dir if needed and takes dir/run.lock; throws RunFolderError naming the holder, IoError
  // (exit code 4) when the folder or the lock cannot be created or written.
  explicit RunFolderLock(const std::string& dir, std::size_t reserveBytes = 0);
  // Shrinks the lock file to its pid line, freeing the reserve. Idempotent.
  void releaseReserve();
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  std::string path_;
  std::size_t pidBytes_ = 0;
  bool reserved_ = false;
};

// The files in dir that a run writes (outputs, checkpoint, temporary files), by name.
std::vector<std::string> runFilesIn(const std::string& dir);
// Removes them (and the trajectory folder). Throws RunFolderError naming a file it cannot remove.
void clearRunFiles(const std::string& dir);

}  // namespace saw
