// `sawtooth sweep SCENE.yaml [--jobs N] [--out DIR] [--slurm FILE] [--parallel FILE] [--dry-run]
//                 [--aggregate-only] [--quick] [--set k=v]...`
// Exit codes: 0 all runs completed, 2 bad input (nothing ran), 3 some run failed, 130/143 interrupted.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runSweepCommand(const std::vector<std::string>& args);

}  // namespace saw
