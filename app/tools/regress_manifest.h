// The manifest of a regression baseline (DIR/manifest.json): which build recorded it (program
// version and commit, compiler, the flags that decide rounding), on which machine, and per case the
// scene, its overrides and snapshot times, the thread count, the scene hash, the final state hash and
// the files kept. `check` reads it to decide whether the baseline is stale (recorded by a build whose
// results need not be bit-identical to this one's) before it compares anything.
#pragma once

#include <string>
#include <vector>

namespace saw {

// What decides whether two builds give the same numbers. Version and commit are recorded but do not
// make a baseline stale: a change of the source is what a check is for.
struct BuildIdentity {
  std::string version, commit, compiler, flags;
};
BuildIdentity thisBuild();

struct ManifestCase {
  std::string name, scene;  // the scene as the suite wrote it
  std::vector<std::string> sets, snapshots;
  int threads = 1;                  // solver.threads
  std::string sceneHash, stateHash; // run.json's scene_hash and state_hash
  std::vector<std::string> images;  // snapshot PNG file names in DIR/<name>/
  double wallSeconds = 0;
  int exitCode = 0;                 // of the recorded run
};

struct RegressManifest {
  std::string suite, suiteFile;
  BuildIdentity build;
  std::string cpu;
  unsigned cores = 0;
  std::string recordedAt;  // UTC, ISO 8601
  std::vector<ManifestCase> cases;

  const ManifestCase* find(const std::string& name) const;
};

std::string manifestJson(const RegressManifest& m);
// Throws std::runtime_error naming the file and, for a malformed entry, the key.
RegressManifest readManifest(const std::string& path);

// Why a baseline does not fit this build: one sentence per difference (compiler, flags, a case's
// thread count, read from the manifest against now and the current cases' threads); empty: it fits.
struct CaseThreads {
  std::string name;
  int threads = 1;
};
std::vector<std::string> staleReasons(const RegressManifest& baseline, const BuildIdentity& now,
                                      const std::vector<CaseThreads>& cases);

}  // namespace saw
