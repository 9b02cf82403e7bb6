// The `sawtooth` command line: a thin dispatcher to the command implementations in app/. The usage
// texts live in app/cli/command_usage.cpp; `--help` (or -h) after any command prints that command's usage.
// Commands throw their errors; the mapping from error to exit code is here and nowhere else.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/exit_codes.h"
#include "app/tools/bench_command.h"
#include "app/cli/command_usage.h"
#include "app/studies/figures_command.h"
#include "app/interchange/liggghts_export_command.h"
#include "app/interchange/liggghts_import.h"
#include "app/run/particle_csv.h"
#include "app/run/provenance.h"
#include "app/tools/exits_command.h"
#include "app/tools/field_command.h"
#include "app/tools/map_command.h"
#include "app/tools/keys_command.h"
#include "app/tools/observer_bench.h"
#include "app/tools/regress_command.h"
#include "app/tools/render_commands.h"
#include "app/run/run_command.h"
#include "app/scene/scene_error.h"
#include "app/studies/sweep_command.h"
#include "app/studies/sensitivity_command.h"
#include "app/studies/tradeoff_command.h"
#include "app/studies/validate_command.h"
#include "app/cli/usage_error.h"
#include "render/io_error.h"
#include "sim/sim_error.h"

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
    {"compare", saw::runCompareCommand},   {"keys", saw::runKeysCommand},
    {"export", saw::runExportCommand},     {"import", saw::runImportCommand},
    {"regress", saw::runRegressCommand},
    {"sensitivity", saw::runSensitivityCommand},
    {"validate", saw::runValidateCommand},
    {"field", saw::runFieldCommand},       {"map", saw::runMapCommand},
    {"exits", saw::runExitsCommand},
    {"bench-observers", saw::runObserverBenchCommand},
};

// The codes are app/cli/exit_codes.h (docs/EXIT_CODES.md is written from it). Commands return 0, 1, 3, 4,
// 5 or 128 + a signal themselves and throw every error; the mapping from error to code is in
// runCommand() below: bad input 2, an output that cannot be written 4, anything else 70.

// `sawtooth help exit-codes [--markdown]`: the table as the help line, or the text of docs/EXIT_CODES.md.
int printExitCodes(const std::vector<std::string>& args) {
  if (args.size() > 2 || (args.size() == 2 && args[1] != "--markdown")) {
    std::fprintf(stderr, "sawtooth help exit-codes: expected nothing or --markdown, found '%s'\n", args.back().c_str());
    return saw::kExitBadInput;
  }
  const std::string text = args.size() == 2 ? saw::exitCodesMarkdown() : saw::exitCodesHelp();
  std::fwrite(text.data(), 1, text.size(), stdout);
  return saw::kExitOk;
}

bool isHelp(const std::string& a) { return a == "--help" || a == "-h"; }

int report(const std::string& cmd, const char* what, int code) {
  std::fprintf(stderr, "%s%s\n", saw::errorPrefix(cmd).c_str(), what);
  return code;
}

// Runs one command and maps what it throws to an exit code. Most specific first: UsageError is an
// invalid_argument; IoError and filesystem_error are runtime_errors.
int runCommand(const Command& c, const std::vector<std::string>& args) {
  const std::string cmd = c.name;
  try {
    return c.run(args);
  } catch (const saw::UsageError& e) {
    return saw::usageError(cmd, e.what());
  } catch (const saw::SceneError& e) {
    return report(cmd, e.what(), saw::kExitBadInput);
  } catch (const saw::ParticleCsvError& e) {
    return report(cmd, e.what(), saw::kExitBadInput);
  } catch (const saw::SimError& e) {
    return report(cmd, e.what(), saw::kExitBadInput);
  } catch (const saw::IoError& e) {
    return report(cmd, e.what(), saw::kExitOutputFailed);
  } catch (const std::filesystem::filesystem_error& e) {
    return report(cmd, e.what(), saw::kExitOutputFailed);
  } catch (const std::invalid_argument& e) {
    return report(cmd, e.what(), saw::kExitBadInput);
  } catch (const std::out_of_range& e) {
    return report(cmd, e.what(), saw::kExitBadInput);
  } catch (const std::runtime_error& e) {
    return report(cmd, e.what(), saw::kExitBadInput);
  } catch (const std::bad_alloc&) {
    return report(cmd, "internal error: out of memory", saw::kExitInternal);
  } catch (const std::exception& e) {
    return report(cmd, (std::string("internal error: ") + e.what()).c_str(), saw::kExitInternal);
  } catch (...) {
    return report(cmd, "internal error: an exception of unknown type", saw::kExitInternal);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fprintf(stderr, "%sno command given\n\n%s", saw::errorPrefix("").c_str(), saw::topLevelHelp().c_str());
    return saw::kExitBadInput;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (isHelp(cmd)) {
    std::printf("%s", saw::topLevelHelp().c_str());
    return saw::kExitOk;
  }
  if (cmd == "--version") {
    std::printf("%s\n", saw::versionLine().c_str());
    return saw::kExitOk;
  }
  if (cmd == "help") {
    if (args.empty()) {
      std::printf("%s", saw::topLevelHelp().c_str());
      return saw::kExitOk;
    }
    if (args[0] == "exit-codes") return printExitCodes(args);
    if (saw::findCommandUsage(args[0])) return saw::printUsage(args[0]);
    std::fprintf(stderr, "%s", saw::unknownCommandText("help", args[0]).c_str());
    return saw::kExitBadInput;
  }
  for (const Command& c : kCommands) {
    if (cmd != c.name) continue;
    if (std::any_of(args.begin(), args.end(), isHelp)) return saw::printUsage(cmd);
    return runCommand(c, args);
  }
  std::fprintf(stderr, "%s", saw::unknownCommandText("", cmd).c_str());
  return saw::kExitBadInput;
}
