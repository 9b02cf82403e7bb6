// A bad command line (unknown option, missing argument, a value out of range). Commands throw it;
// main() prints the reason and the command's usage text (app/cli/command_usage.h, one text per command)
// and exits with code 2 (app/main.cpp). It is an std::invalid_argument, as cli_args' parsers throw.
#pragma once

#include <stdexcept>

namespace saw {

struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace saw
