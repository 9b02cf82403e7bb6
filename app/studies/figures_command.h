// `sawtooth figures [--quick] [--only fig5[,fig8]] [--jobs N] [--out DIR] [--report FILE] [--scenes DIR]
//                   [--compose-only] [--docs-figures DIR]`:
// runs (or reuses) every run the requested figures need, composes DIR/fig2.png ... fig8.png and the
// movies, and writes REPRODUCTION.md (the full report at the top of the repository links compact copies
// of the images in docs/figures, which can be committed; --docs-figures DIR picks another folder). Exit codes: 0 ok, 2 bad input (nothing ran), 3 some run failed
// or a figure could not be drawn, 130/143 interrupted.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runFiguresCommand(const std::vector<std::string>& args);

}  // namespace saw
