// `sawtooth field`: maps of the coarse-grained fields a run wrote (output.fields; app/run/field_files.h)
// — a colour map with its colour bar and unit, the container outline, velocity arrows — one panel per run
// folder (the per-species packing fractions side by side for `--quantity species`).
#pragma once

#include <string>
#include <vector>

namespace saw {

int runFieldCommand(const std::vector<std::string>& args);

}  // namespace saw
