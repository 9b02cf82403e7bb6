// `sawtooth map`: a colour map of a sweep over two of its axes (a phase diagram), from aggregate.csv
// files: a value's mean over the seeds of the completed runs in each cell, one panel per file on one
// colour scale with a colour bar, lines of constant dimensionless acceleration Gamma = A (2 pi f)^2 / g or
// of constant peak drive speed 2 pi f A over a frequency-amplitude grid, marked points, and the same
// numbers as a Markdown table.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runMapCommand(const std::vector<std::string>& args);

}  // namespace saw
