// A regression suite file, read with the scene reader's key machinery: its keys are one table
// (regressSuiteKeys; `sawtooth keys --regress` lists them and docs/REGRESS_SUITE.md is their reference), so a
// misspelled or misplaced key, a wrong value or a key nobody reads is a SceneError naming the suite
// file, line, column and key path (`cases[2].tolerances.series.q`) — with "did you mean" for a key —
// before anything runs. Suite-level `set`, `snapshots` and `tolerances` apply to every case; a case's
// own keys add to (set) or replace (snapshots, each tolerance) them.
//
//   name: smoke
//   set: ["solver.dt=1e-5 s"]
//   snapshots: [0, end]
//   tolerances: {image: {bad_pixels: 8, threshold: 48}, series: {q: 1.0, kinetic_energy: 1e-5},
//                fields: {fields_mean.csv: {packing_fraction: 0.02, vx: 0.005}}, state_hash: report}
//   cases:
//     - {name: gates, scene: ../fig8_continuous.yaml, set: ["solver.duration=0.3 s"]}
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace saw {

struct SceneKey;

// A coarse-grained field file of the case's run (OUT/fields/FILE: fields_mean.csv or fields_NNNNNN.csv,
// docs/OBSERVABLES.md) and its columns compared, each with the largest absolute deviation allowed over the
// grid's nodes (in the column's SI unit).
struct FieldTolerance {
  std::string file;
  std::vector<std::pair<std::string, double>> columns;
};

// How a case's outputs may differ from the baseline and still pass.
struct RegressTolerances {
  std::int64_t badPixels = 8;  // the compare metric's tolerance (render/image_compare.h)
  int threshold = 48;          // its per-channel threshold [0, 255]
  // series.csv columns compared, with the largest absolute deviation allowed (in the column's SI unit).
  // Columns not listed are not compared.
  std::vector<std::pair<std::string, double>> series;
  // Field files compared node by node; files not listed are not compared (and not kept in the baseline).
  std::vector<FieldTolerance> fields;
  bool stateHashMustMatch = false;  // false: a differing final state hash is reported, not a failure
};

struct RegressCase {
  std::string name;       // [A-Za-z0-9_.-]+, unique in the suite: the case's folder name
  std::string scenePath;  // resolved against the suite file's folder
  std::string sceneAsWritten;
  std::vector<std::string> sets;       // the suite's, then the case's
  std::vector<std::string> snapshots;  // output.snapshots entries as written ("0", "0.5 s", "end")
  RegressTolerances tolerances;
  std::size_t index = 0;  // in the suite's list
  int line = 0;           // of the case in the suite file
  int setLine = 0;        // of its set list; 0 when it has none
  std::size_t suiteSets = 0;                 // sets[0, suiteSets) are the suite's
  int suiteSetLine = 0, snapshotsLine = 0;   // of the suite's set list, of the snapshot list in force
};

struct RegressSuite {
  std::string path;  // the suite file as given
  std::string name;
  std::vector<RegressCase> cases;
};

// The suite file's keys: name, set, snapshots, tolerances (image, series, fields, state_hash), cases[] (name,
// scene, set, snapshots, tolerances).
const SceneKey& regressSuiteKeys();
// The text of docs/REGRESS_SUITE.md: the table's reference (`sawtooth keys --regress --markdown`).
std::string regressSuiteKeysMarkdown();

// Throws SceneError (file, line, column, key path, expected, found).
RegressSuite readRegressSuite(const std::string& path);
// The same for text held in memory; displayName names it in messages and is the base for scene paths.
RegressSuite readRegressSuiteFromString(const std::string& text, const std::string& displayName);

}  // namespace saw
