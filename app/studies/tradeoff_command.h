// `sawtooth tradeoff [SCENE.yaml] [--quick] [--out DIR] [--resume]`: the speed/accuracy study
// (docs/TRADEOFF.md). Every candidate of tradeoffGrid() is measured against a converged reference (gear5, 100
// steps per shortest collision, real moduli, slab): head-on restitution per contact type, peak
// overlap, energy residual, and the q(t) / dx_cm(t) curves of a short cell run from one shared settled
// initial state, compared with the seed-to-seed spread. Cost is particle-steps per second (median of
// three bursts). Writes DIR/tradeoff.csv, DIR/tradeoff.md, DIR/pareto.png and DIR/cells/<name>.json
// (the cache that --resume reuses). Without SCENE the base is the paper's materials in a 6-tooth cell
// with 200 beads and 0.5 s of shaking; --quick is a < 2 minute smoke version (40 beads, 0.03 s, five candidates).
// Exit codes: 0 done, 2 bad input.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.h"

namespace saw {

int runTradeoffCommand(const std::vector<std::string>& args);

// The base scene used without SCENE.yaml: paperDefaultScene() in a 6-tooth, 12 cm cell with plain end
// walls and 100 + 100 beads.
Scene defaultTradeoffScene();

}  // namespace saw
