#include "app/studies/sweep_job_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace saw {

std::string commandLine(const std::string& exe, const ChildRun& run) {
  std::string o = shellQuote(exe);
  for (const std::string& a : run.args) {
    o += ' ';  // appended in two steps: `" " + std::string&&` trips GCC 12's false -Wrestrict (bug 105329)
    o += shellQuote(a);
  }
  return o;
}

std::string parallelJobList(const SweepPlan& plan, const std::string& exe) {
  std::string o;
  for (const ChildRun& c : plan.children) o += commandLine(exe, c) + "\n";
  return o;
}

std::string slurmMemory(std::size_t beads, bool render) {
  // Peak resident sizes measured with /usr/bin/time (Release, Debian 12): without rendering 81 MB at
  // 20 and at 300 beads, 87 MB at 5000 (about 1.2 kB per bead); rendering (OSMesa, the encoder) adds
  // 92 MB at 300 beads. Rounded up here (the series kept for the plots also grows with the duration),
  // then doubled as the margin.
  constexpr double kBaseMb = 100, kMbPerBead = 0.004, kRenderMb = 150;
  const double mb = 2 * (kBaseMb + kMbPerBead * static_cast<double>(beads) + (render ? kRenderMb : 0));
  const long rounded = static_cast<long>(std::ceil(std::max(mb, 256.0) / 64) * 64);
  return std::to_string(rounded) + "M";
}

SlurmResources slurmResources(const SweepPlan& plan, double secondsPerStepFirstRun, const SlurmResources& given) {
  SlurmResources r = given;
  int threads = 1;
  double longest = 0;
  std::size_t beads = 0;
  const double beads0 = plan.children.empty() ? 1.0 : std::max<double>(1, static_cast<double>(plan.children[0].beads));
  for (const ChildRun& c : plan.children) {
    threads = std::max(threads, c.threads);
    beads = std::max(beads, c.beads);
    // A step's cost grows with the bead count (contacts per bead are alike across a sweep).
    longest = std::max(longest, c.steps * secondsPerStepFirstRun * static_cast<double>(c.beads) / beads0);
  }
  if (r.cpusPerTask <= 0) r.cpusPerTask = threads;
  // Rendering is not in the estimate: it doubles the allowance.
  if (r.time.empty())
    r.time = slurmDuration(std::max(kSlurmTimeMargin * longest * (plan.spec.render ? 2 : 1), 60.0 * kSlurmMinMinutes));
  if (r.mem.empty()) r.mem = slurmMemory(beads, plan.spec.render);
  return r;
}

std::string slurmScript(const SweepPlan& plan, const std::string& exe, const SlurmResources& res,
                        const std::string& aggregateHint) {
  const std::size_t n = plan.children.size();
  std::string o = "#!/bin/bash\n";
  o += "# Slurm job array for the sweep of " + plan.spec.scenePath + ": " + std::to_string(n) +
       " independent runs, one per array task.\n";
  o += "# Submit with: sbatch FILE (from any folder). Resubmitting it is safe: a finished run is skipped, an\n"
       "# interrupted one continues from its checkpoint. Each run appends its progress to its folder's log.txt.\n";
  o += "# --time and --mem come from `sawtooth check`'s estimate with a margin (sweep --slurm-time / --slurm-mem).\n";
  o += "# Afterwards: " + aggregateHint + "\n";
  o += "#SBATCH --job-name=sawtooth-sweep\n";
  o += "#SBATCH --array=0-" + std::to_string(n ? n - 1 : 0) + "\n";
  o += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" + std::to_string(std::max(res.cpusPerTask, 1)) + "\n";
  o += "#SBATCH --time=" + res.time + "\n";
  o += "#SBATCH --mem=" + res.mem + "\n";
  o += "#SBATCH --chdir=" + sbatchQuote(plan.outDir) + "\n";
  o += "#SBATCH --output=" + sbatchQuote(slurmPatternLiteral(plan.outDir) + "/slurm-%A_%a.out") + "\n";
  o += "set -euo pipefail\n";
  o += "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t i = 0; i < n; ++i) o += "  " + std::to_string(i) + ") " + commandLine(exe, plan.children[i]) + " ;;\n";
  o += "  *) echo \"no run for task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  return o;
}

}  // namespace saw
