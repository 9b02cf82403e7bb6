// A run owns its output folder. While it runs it holds `run.lock` (its pid, created atomically), so a
// second run into the same folder refuses and names the holder; the lock of a process that no longer
// exists is taken over. A fresh run refuses a folder that holds another run's files unless the user
// asks to continue it (--resume, --extend) or to replace it (--force, which removes only the files a
// run writes, never anything else).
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
  // Creates dir if needed and takes dir/run.lock; throws RunFolderError naming the holder.
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  std::string path_;
};

// The files in dir that a run writes (outputs, checkpoint, temporary files), by name.
std::vector<std::string> runFilesIn(const std::string& dir);
// Removes them (and the trajectory folder). Throws RunFolderError naming a file it cannot remove.
void clearRunFiles(const std::string& dir);

}  // namespace saw
