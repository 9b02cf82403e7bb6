// A scene the solver cannot run (e.g. the beads do not fit in the initial lattice). The app reports
// it like a validation error (exit code 2).
#pragma once

#include <stdexcept>
#include <string>

namespace saw {

struct SimError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace saw
