// `sawtooth tradeoff observables [--run] [--jobs N] [--settings A,B] [--scenes A,B] [--out DIR]
//                                [--records DIR] [--docs FILE] [--docs-figures DIR] [--quick]`:
// the trade-off study on the paper's observables (app/studies/tradeoff_observables.h, docs/TRADEOFF.md).
// --run runs the plan's missing runs first (the selection: --settings, --scenes); the report always
// reduces every recorded run. Writes DIR/observables.md, observables.csv, observables.json (its twin),
// observables_pareto.png and RECORDS/evidence.json; --docs FILE rewrites the study's section of FILE
// between its markers.
// Exit codes: 0 done, 2 bad input, 3 a run failed, 128 + signal when interrupted.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runTradeoffObservablesCommand(const std::vector<std::string>& args);

}  // namespace saw
