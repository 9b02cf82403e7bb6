// A bad command line (unknown option, missing argument, a value out of range). Commands throw it;
// main() prints the reason and the command's usage line and exits with code 2 (app/main.cpp).
#pragma once

#include <stdexcept>
#include <string>

namespace saw {

struct UsageError : std::runtime_error {
  std::string usage;  // "sawtooth render STATE.csv --scene SCENE.yaml ..."; empty: none to show

  UsageError(const std::string& why, std::string usageLine)
      : std::runtime_error(why), usage(std::move(usageLine)) {}
};

}  // namespace saw
