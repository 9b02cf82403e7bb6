#include "app/studies/sweep_plan.h"

#include <filesystem>

#include "app/run/output_files.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_aggregate.h"

namespace saw {

SweepPlan planSweep(const std::string& scenePath, const std::string& outDir, const std::vector<std::string>& sets,
                    bool quick) {
  SweepPlan p;
  p.spec = readSweepSpec(scenePath, sets, quick);
  p.runs = expandSweep(p.spec);
  p.outDir = outDir;
  p.frozenPath = outDir + "/sweep_scene.json";
  const Scene base = readSceneFromString(p.spec.sceneText, scenePath, p.spec.overrides);
  p.frozenText = resolvedSceneJson(base);
  for (const SweepRun& r : p.runs) {
    ChildRun c;
    c.dir = outDir + "/" + r.folder;
    // The frozen scene already holds the sweep-wide overrides; the child gets the axis values and seed.
    const std::vector<std::string> own(r.overrides.begin() + static_cast<long>(p.spec.overrides.size()),
                                       r.overrides.end());
    // --continue: a rerun (sweep again, a resubmitted job) resumes an interrupted run from its checkpoint.
    c.args = {"run", p.frozenPath, "--out", c.dir, "--continue"};
    for (const std::string& o : own) c.args.insert(c.args.end(), {"--set", o});
    if (!p.spec.render) c.args.push_back("--no-render");
    c.args.push_back("--quiet");
    Scene s = readSceneFromString(p.frozenText, p.frozenPath, own);
    if (!p.spec.render) s.output.render = false;
    c.expectedHash = sceneHashHex(resolvedSceneJson(s));
    int beads = 0;
    for (const Species& sp : s.species) beads += sp.count;
    c.cost = (s.solver.duration + s.solver.settleTime) * beads;
    c.duration = s.solver.duration;
    p.children.push_back(std::move(c));
  }
  return p;
}

void writeFrozenScene(const SweepPlan& plan) {
  std::filesystem::create_directories(plan.outDir);
  writeFileAtomic(plan.frozenPath, plan.frozenText);
}

std::vector<RunSummary> writeAggregate(const SweepPlan& plan) {
  std::vector<RunSummary> rows = aggregateSweep(plan.spec, plan.runs, plan.outDir);
  std::filesystem::create_directories(plan.outDir);
  writeFileAtomic(plan.outDir + "/aggregate.csv", aggregateCsv(plan.spec, rows));
  return rows;
}

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-+=./:,@%") ==
                        std::string::npos)
    return s;
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string commandLine(const std::string& exe, const ChildRun& run) {
  std::string o = shellQuote(exe);
  for (const std::string& a : run.args) {
    o += ' ';  // appended in two steps: `" " + std::string&&` trips GCC 12's false -Wrestrict (bug 105329)
    o += shellQuote(a);
  }
  return o;
}

std::string parallelJobList(const SweepPlan& plan, const std::string& exe, const std::string& cwd) {
  std::string o;
  for (const ChildRun& c : plan.children) o += "cd " + shellQuote(cwd) + " && " + commandLine(exe, c) + "\n";
  return o;
}

std::string slurmScript(const SweepPlan& plan, const std::string& exe, const std::string& cwd) {
  const std::size_t n = plan.children.size();
  std::string o = "#!/bin/bash\n";
  o += "# Slurm job array for the sweep of " + plan.spec.scenePath + ": " + std::to_string(n) +
       " independent runs, one per array task.\n";
  o += "# Submit with: sbatch FILE. Afterwards: sawtooth sweep " + shellQuote(plan.spec.scenePath) + " --out " +
       shellQuote(plan.outDir) + " --aggregate-only\n";
  o += "#SBATCH --job-name=sawtooth-sweep\n";
  o += "#SBATCH --array=0-" + std::to_string(n ? n - 1 : 0) + "\n";
  o += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  o += "#SBATCH --output=" + plan.outDir + "/slurm-%A_%a.out\n";
  o += "set -euo pipefail\n";
  o += "cd " + shellQuote(cwd) + "\n";
  o += "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t i = 0; i < n; ++i) o += "  " + std::to_string(i) + ") " + commandLine(exe, plan.children[i]) + " ;;\n";
  o += "  *) echo \"no run for task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  return o;
}

}  // namespace saw
