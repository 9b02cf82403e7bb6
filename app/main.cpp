// The `sawtooth` command line: a thin dispatcher to the command implementations in app/. The usage
// texts live in app/command_usage.cpp; `--help` (or -h) after any command prints that command's usage.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/bench_command.h"
#include "app/command_usage.h"
#include "app/figures_command.h"
#include "app/provenance.h"
#include "app/render_commands.h"
#include "app/run_command.h"
#include "app/sweep_command.h"
#include "app/tradeoff_command.h"

namespace {

using Handler = int (*)(const std::vector<std::string>&);

struct Command {
  const char* name;
  Handler run;
};

// Every name here has an entry in commandUsages() (the CLI test runs `--help` for each).
const Command kCommands[] = {
    {"run", saw::runRunCommand},           {"check", saw::runCheckCommand},
    {"sweep", saw::runSweepCommand},       {"figures", saw::runFiguresCommand},
    {"tradeoff", saw::runTradeoffCommand}, {"bench", saw::runBenchCommand},
    {"bench-render", saw::runBenchRenderCommand}, {"render", saw::runRenderCommand},
    {"plot", saw::runPlotCommand},         {"panel", saw::runPanelCommand},
    {"compare", saw::runCompareCommand},
};

bool isHelp(const std::string& a) { return a == "--help" || a == "-h"; }

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fprintf(stderr, "sawtooth: no command given\n\n%s", saw::topLevelHelp().c_str());
    return 2;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (isHelp(cmd)) {
    std::printf("%s", saw::topLevelHelp().c_str());
    return 0;
  }
  if (cmd == "--version") {
    std::printf("%s\n", saw::versionLine().c_str());
    return 0;
  }
  if (cmd == "help") {
    if (args.empty()) {
      std::printf("%s", saw::topLevelHelp().c_str());
      return 0;
    }
    if (saw::findCommandUsage(args[0])) return saw::printUsage(args[0]);
    std::fprintf(stderr, "sawtooth help: %s\n", saw::unknownCommandMessage(args[0]).c_str());
    return 2;
  }
  for (const Command& c : kCommands) {
    if (cmd != c.name) continue;
    if (std::any_of(args.begin(), args.end(), isHelp)) return saw::printUsage(cmd);
    return c.run(args);
  }
  std::fprintf(stderr, "sawtooth: %s\n\n%s", saw::unknownCommandMessage(cmd).c_str(), saw::topLevelHelp().c_str());
  return 2;
}
