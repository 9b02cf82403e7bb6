// An output file that cannot be written (a missing folder, no permission, disk full, a failed rename).
// The writers of every output (PNG, movie, CSV, JSON) throw it; main() exits with code 4
// (app/main.cpp, docs/EXIT_CODES.md). An input that cannot be read is bad input instead (code 2).
#pragma once

#include <stdexcept>
#include <string>

namespace saw {

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace saw
