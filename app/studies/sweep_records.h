// Compact records of a sweep's finished runs (`sweep --records DIR`): one small JSON file per run,
// DIR/<run folder>.json, with the run's row of aggregate.csv (its means over the window, t90, run time),
// the scene hash it ran with and the commit that made it. The run folders live in outputs/, which a fresh
// checkout does not have, and their series are far too large to commit; with the records committed, a
// sweep resumes in any checkout (a recorded run of the same scene hash is not run again) and aggregates
// (the record stands for its folder). Beside the records, DIR/sweep_scene.json keeps the sweep's scene
// (the one every run read before its own axis values and seed, which its folder names) reduced to what
// decides the series (app/scene/scene_equivalence.h). A record counts for a planned run of the same
// folder when its scene hash is the run's, or when the plan's sweep scene is the recorded one across
// program versions (every recorded value unchanged, keys added since at their defaults). Any other record
// is stale: it is ignored, and the run runs again.
#pragma once

#include <optional>
#include <string>

#include "app/studies/sweep_aggregate.h"

namespace saw {

// Whether DIR/sweep_scene.json records this sweep scene (resolved JSON text, sweep_scene.json of the
// plan) across program versions; false without one. why: the first difference, when there is one.
bool recordsOfThisSweep(const std::string& recordsDir, const std::string& frozenSceneText, std::string* why = nullptr);

// Throws UsageError (exit 2) when DIR holds the records of another sweep scene, naming the first
// difference: one records folder keeps one sweep, so that no record of another is overwritten.
void requireRecordsOfThisSweep(const std::string& recordsDir, const std::string& frozenSceneText);

// Write DIR/sweep_scene.json for this sweep scene (atomically; creates DIR) unless it records it already.
void writeRecordsScene(const std::string& recordsDir, const std::string& frozenSceneText);

// DIR/<folder>.json.
std::string sweepRecordPath(const std::string& recordsDir, const std::string& folder);

// Write the record of a completed run (atomically; creates DIR). sceneHash: the run's scene hash.
void writeSweepRecord(const std::string& recordsDir, const RunSummary& row, const std::string& sceneHash);

// The recorded summary of the run in `folder` when DIR holds a record of it with that scene hash, or of
// any hash when sameSweep (recordsOfThisSweep); nullopt when there is none or it is stale (then `stale` is
// set). Throws std::runtime_error naming the file and what is wrong when the file is not such a record.
std::optional<RunSummary> readSweepRecord(const std::string& recordsDir, const std::string& folder,
                                          const std::string& expectedHash, bool sameSweep = false,
                                          bool* stale = nullptr);

}  // namespace saw
