#include "app/tools/regress_run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "app/run/run_record.h"
#include "app/run/run_command.h"

namespace saw {

std::vector<std::string> snapshotImages(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("snapshot_", 0) == 0 && e.path().extension() == ".png") names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

CaseRun runCase(const RegressCase& c, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> args{c.scenePath, "--out", dir, "--force", "--quiet"};
  for (const std::string& s : caseRunOverrides(c)) args.insert(args.end(), {"--set", s});
  CaseRun r;
  r.dir = dir;
  const auto t0 = std::chrono::steady_clock::now();
  r.exitCode = runRunCommand(args);
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (const std::optional<RunRecord> record = readRunRecord(dir)) {
    r.sceneHash = record->sceneHash;
    r.stateHash = record->solver ? record->solver->stateHash : "";
  }
  r.images = snapshotImages(dir);
  return r;
}

}  // namespace saw
