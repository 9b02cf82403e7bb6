// Running one case of a regression suite: `sawtooth run` in this process, into a folder of its own,
// with the case's overrides (app/tools/regress_suite.h), then what the comparison needs from the
// folder: the exit code, the scene and final state hashes of run.json, the snapshot PNGs.
#pragma once

#include <string>
#include <vector>

#include "app/tools/regress_suite.h"

namespace saw {

struct CaseRun {
  std::string dir;
  int exitCode = 0;
  std::string sceneHash, stateHash;  // run.json; empty when it has none
  std::vector<std::string> images;   // snapshot_<t>.png file names in dir, sorted
  double wallSeconds = 0;            // of the whole run command
};

// Runs the case into dir (run files of an earlier run there are replaced). Run errors are in
// exitCode and on stderr, never thrown.
CaseRun runCase(const RegressCase& c, const std::string& dir);

// The snapshot_*.png file names in dir, sorted.
std::vector<std::string> snapshotImages(const std::string& dir);

}  // namespace saw
