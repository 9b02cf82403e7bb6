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

#include "app/tools/bench_command.h"
#include "app/cli/command_usage.h"
#include "app/studies/figures_command.h"
#include "app/interchange/liggghts_export_command.h"
#include "app/interchange/liggghts_import.h"
#include "app/run/particle_csv.h"
#include "app/run/provenance.h"
#include "app/tools/field_command.h"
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
    {"field", saw::runFieldCommand},
    {"bench-observers", saw::runObserverBenchCommand},
};

// Exit codes: this table, docs/EXIT_CODES.md and the help text say the same. Commands return 0, 1
// (compare: images differ; regress: regressed), 2 (check: REFUSED), 3 (numerical abort), 4, 5 (regress:
// stale baseline) or 129/130/143 themselves and throw
// every error; the mapping from error to code is in runCommand() below.
//
//   code  meaning                                   raised as
//   0     success
//   1     compare: the images differ                 returned by compare
//         regress check: a case regressed            returned by regress
//   2     bad input                                   UsageError (bad command line: the reason, then the
//                                                     command's usage), SceneError (scene file or --set),
//                                                     ParticleCsvError (a particle state file), SimError (a
//                                                     scene the solver cannot set up), std::invalid_argument /
//                                                     std::out_of_range, and any other std::runtime_error
//                                                     (an input file that cannot be read or used: the
//                                                     message names it); check's REFUSED verdict
//   3     numerical abort (run; sweep: a run of it)   returned by the command
//   4     an output cannot be written                 IoError, std::filesystem::filesystem_error; returned
//                                                     by run when an output failed during the run (its
//                                                     run.json says write_failed), by sweep for such a run
//   5     regress check: the baseline is stale       returned by regress (another compiler, flags or
//                                                     thread count recorded it)
//   70    internal error (a bug: please report it)    any other std::exception (std::bad_alloc,
//                                                     std::logic_error), or an exception of no known type
//   129   stopped by SIGHUP, outputs valid            returned by run / sweep
//   130   stopped by SIGINT, outputs valid            returned by run / sweep (sweep also when one of its
//                                                     runs was interrupted or killed by a signal)
//   143   stopped by SIGTERM, outputs valid           returned by run / sweep
enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 2,
  kExitOutput = 4,
  kExitInternal = 70,
};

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
    return report(cmd, e.what(), kExitBadInput);
  } catch (const saw::ParticleCsvError& e) {
    return report(cmd, e.what(), kExitBadInput);
  } catch (const saw::SimError& e) {
    return report(cmd, e.what(), kExitBadInput);
  } catch (const saw::IoError& e) {
    return report(cmd, e.what(), kExitOutput);
  } catch (const std::filesystem::filesystem_error& e) {
    return report(cmd, e.what(), kExitOutput);
  } catch (const std::invalid_argument& e) {
    return report(cmd, e.what(), kExitBadInput);
  } catch (const std::out_of_range& e) {
    return report(cmd, e.what(), kExitBadInput);
  } catch (const std::runtime_error& e) {
    return report(cmd, e.what(), kExitBadInput);
  } catch (const std::bad_alloc&) {
    return report(cmd, "internal error: out of memory", kExitInternal);
  } catch (const std::exception& e) {
    return report(cmd, (std::string("internal error: ") + e.what()).c_str(), kExitInternal);
  } catch (...) {
    return report(cmd, "internal error: an exception of unknown type", kExitInternal);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fprintf(stderr, "%sno command given\n\n%s", saw::errorPrefix("").c_str(), saw::topLevelHelp().c_str());
    return kExitBadInput;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (isHelp(cmd)) {
    std::printf("%s", saw::topLevelHelp().c_str());
    return kExitOk;
  }
  if (cmd == "--version") {
    std::printf("%s\n", saw::versionLine().c_str());
    return kExitOk;
  }
  if (cmd == "help") {
    if (args.empty()) {
      std::printf("%s", saw::topLevelHelp().c_str());
      return kExitOk;
    }
    if (saw::findCommandUsage(args[0])) return saw::printUsage(args[0]);
    std::fprintf(stderr, "%s", saw::unknownCommandText("help", args[0]).c_str());
    return kExitBadInput;
  }
  for (const Command& c : kCommands) {
    if (cmd != c.name) continue;
    if (std::any_of(args.begin(), args.end(), isHelp)) return saw::printUsage(cmd);
    return runCommand(c, args);
  }
  std::fprintf(stderr, "%s", saw::unknownCommandText("", cmd).c_str());
  return kExitBadInput;
}
