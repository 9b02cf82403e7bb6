// From a scene with a sweep block to the list of child runs. The sweep folder holds the plan frozen:
// the scene as resolved JSON (sweep_scene.json, which the runs read) and sweep_plan.json (the axes,
// seeds, averaging window, every run's folder, overrides and expected scene hash, and a hash of all
// of it), so a later edit of the scene file can neither mix into a resumed sweep nor change what an
// aggregation counts; one folder per run, aggregate.csv, and optionally Slurm / GNU parallel job files
// (sweep_job_files.h) that run exactly the same command lines. Every path in a plan is absolute.
#pragma once

#include <string>
#include <vector>

#include "app/studies/sweep_runner.h"
#include "app/studies/sweep_spec.h"

namespace saw {

struct SweepPlan {
  SweepSpec spec;
  std::vector<SweepRun> runs;
  std::string outDir;                // the sweep folder, absolute
  std::string frozenPath;            // outDir/sweep_scene.json
  std::string frozenText;            // its content
  std::string planHash;              // of the frozen scene and every run's folder, overrides and scene hash
  std::vector<ChildRun> children;    // one per run, same order
};

// Read and validate (SceneError on any problem), expand, and build the child command lines.
SweepPlan planSweep(const std::string& scenePath, const std::string& outDir, const std::vector<std::string>& sets,
                    bool quick);

// Write outDir/sweep_scene.json (the children read it) and outDir/sweep_plan.json.
void writeFrozenScene(const SweepPlan& plan);

// The plan frozen in outDir/sweep_plan.json (children without command lines: enough to aggregate).
// Throws SceneError naming the file when it is missing or damaged.
SweepPlan readFrozenPlan(const std::string& outDir);

// The scene hash of a frozen scene text (sceneHashHex of it, 16 hex digits).
std::string frozenSceneHash(const SweepPlan& plan);

// Write outDir/aggregate.csv from the run folders and return the rows. A run whose run.json carries
// another scene hash than the plan expects counts as "other_scene"; the means of a run that did not
// complete are left out (nan) unless includeIncomplete. With a recordsDir (sweep_records.h), each
// completed run's record is written there, and a run without a completed folder takes its record's row.
std::vector<struct RunSummary> writeAggregate(const SweepPlan& plan, bool includeIncomplete = false,
                                              const std::string& recordsDir = {});

}  // namespace saw
