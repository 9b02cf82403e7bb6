// `sawtooth sensitivity [PLAN.yaml] [--out DIR] [--jobs N] [--quick] [--resume] [--only PARAM,...]
//                       [--dry-run] [--report FILE] [--report-only] [--scenes DIR]`:
// the sensitivity of the paper's claims to what it leaves unstated (scenes/sensitivity.yaml). Runs the
// one-at-a-time points, then the crossed ones, as resumable child runs (DIR/<param>=<value>/runs/...;
// finished runs are reused), then writes the report (docs/SENSITIVITY.md for the full study). Exit codes:
// 0 ok, 2 bad input (nothing ran), 3 some run failed, 130/143 interrupted (the report is still written).
#pragma once

#include <string>
#include <vector>

namespace saw {

int runSensitivityCommand(const std::vector<std::string>& args);

}  // namespace saw
