// From a scene with a sweep block to the list of child runs: the sweep folder holds the scene frozen
// as resolved JSON (sweep_scene.json, so a later edit of the scene file cannot mix into a resumed
// sweep unnoticed), one folder per run, aggregate.csv, and optionally Slurm / GNU parallel job files
// that run exactly the same command lines.
#pragma once

#include <string>
#include <vector>

#include "app/studies/sweep_runner.h"
#include "app/studies/sweep_spec.h"

namespace saw {

struct SweepPlan {
  SweepSpec spec;
  std::vector<SweepRun> runs;
  std::string outDir;                // the sweep folder
  std::string frozenPath;            // outDir/sweep_scene.json
  std::string frozenText;            // its content
  std::vector<ChildRun> children;    // one per run, same order
};

// Read and validate (SceneError on any problem), expand, and build the child command lines.
SweepPlan planSweep(const std::string& scenePath, const std::string& outDir, const std::vector<std::string>& sets,
                    bool quick);

// Write outDir/sweep_scene.json (the children read it).
void writeFrozenScene(const SweepPlan& plan);

// Write outDir/aggregate.csv from the run folders and return the rows.
std::vector<struct RunSummary> writeAggregate(const SweepPlan& plan);

// POSIX shell quoting ('...' with ' escaped) where needed.
std::string shellQuote(const std::string& s);
// "EXE run SCENE --out DIR --set k=v ... --quiet", shell-quoted.
std::string commandLine(const std::string& exe, const ChildRun& run);
// One command per line, for `parallel --jobs N < FILE`; run from cwd.
std::string parallelJobList(const SweepPlan& plan, const std::string& exe, const std::string& cwd);
// A Slurm job array (one task per run) running the same command lines.
std::string slurmScript(const SweepPlan& plan, const std::string& exe, const std::string& cwd);

}  // namespace saw
