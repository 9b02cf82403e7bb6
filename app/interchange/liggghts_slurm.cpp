#include "app/interchange/liggghts_slurm.h"

#include <algorithm>

#include "app/cli/shell_text.h"
#include "app/interchange/liggghts_deck.h"

namespace saw {

std::string liggghtsSlurmTime(long steps, std::size_t beads, int ranks) {
  const double seconds = static_cast<double>(steps) * static_cast<double>(beads) /
                         (std::max(ranks, 1) * kLiggghtsRankRate);
  return slurmDuration(std::max(kSlurmTimeMargin * seconds, 60.0 * kSlurmMinMinutes));
}

std::string liggghtsSlurmScript(const LiggghtsSlurmJob& j) {
  const int ranks = std::max(j.ranks, 1);
  const std::string time = j.time.empty() ? liggghtsSlurmTime(j.steps, j.beads, ranks) : j.time;
  std::string o = "#!/bin/bash\n";
  o += "# The LIGGGHTS run of the Sawtooth export in " + j.exportDir + ": " + std::to_string(j.beads) + " beads, " +
       std::to_string(j.steps) + " steps, on " + std::to_string(ranks) + " MPI ranks.\n";
  o += "# Submit with: sbatch FILE (from any folder). It writes dump.<step>.liggghts into the export folder.\n";
  o += "# --time: " + std::to_string(j.steps) + " steps x " + std::to_string(j.beads) + " beads at " +
       std::to_string(static_cast<long>(kLiggghtsRankRate / 1e6)) +
       " M particle-steps/s per rank, times 3, at least 10 minutes (export --slurm-time T sets it).\n";
  o += "# Afterwards: " + j.importHint + "\n";
  o += "#SBATCH --job-name=sawtooth-liggghts\n";
  o += "#SBATCH --ntasks=" + std::to_string(ranks) + "\n";
  o += "#SBATCH --cpus-per-task=1\n";
  o += "#SBATCH --time=" + time + "\n";
  o += "#SBATCH --chdir=" + sbatchQuote(j.exportDir) + "\n";
  o += "#SBATCH --output=" + sbatchQuote(slurmPatternLiteral(j.exportDir) + "/slurm-%j.out") + "\n";
  o += "set -euo pipefail\n";
  o += "cd " + shellQuote(j.exportDir) + "\n";
  // Open MPI refuses to start as root unless told; in the job's allocation it places the ranks itself.
  o += "root=()\n[ \"$(id -u)\" = 0 ] && root=(--allow-run-as-root)\n";
  o += "mpirun \"${root[@]}\" -np \"${SLURM_NTASKS:-" + std::to_string(ranks) + "}\" liggghts -in " + kLiggghtsDeck +
       " -var nsteps " + std::to_string(j.steps) + "\n";
  return o;
}

}  // namespace saw
