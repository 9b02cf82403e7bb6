// Text for shells and Slurm: POSIX quoting, the quoting of #SBATCH values and output patterns, and
// Slurm's duration format. Used by every command that writes a command line or a job script (the
// sweep's job files, the LIGGGHTS export's Slurm job, the reports' git calls).
#pragma once

#include <string>

namespace saw {

// POSIX shell quoting ('...' with ' escaped) where needed.
std::string shellQuote(const std::string& s);
// A value in an #SBATCH line: sbatch splits the line at blanks except inside double quotes, which it
// takes off; it knows no escape for a double quote itself, so such a path throws std::invalid_argument.
std::string sbatchQuote(const std::string& s);
// An #SBATCH --output pattern naming s literally (% written %%).
std::string slurmPatternLiteral(const std::string& s);
// Every Slurm job's --time estimate is this many times the expected run time, and at least this long.
constexpr double kSlurmTimeMargin = 3;
constexpr int kSlurmMinMinutes = 10;
// "[D-]HH:MM:SS" for a number of seconds, rounded up to whole minutes.
std::string slurmDuration(double seconds);

}  // namespace saw
