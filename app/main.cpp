// The `sawtooth` command line: a thin dispatcher to the command implementations in app/.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench_command.h"
#include "app/figures_command.h"
#include "app/particle_csv.h"
#include "app/render_commands.h"
#include "app/run_command.h"
#include "app/scene_error.h"
#include "app/sweep_command.h"
#include "app/tradeoff_command.h"
#include "app/usage_error.h"
#include "render/io_error.h"
#include "render/render_bench.h"
#include "sim/sim_error.h"

namespace {

const char* kHelp =
    "sawtooth " SAWTOOTH_VERSION " - DEM of steel/plastic beads in a shaken sawtooth Hele-Shaw cell\n"
    "\n"
    "usage:\n"
    "  sawtooth run SCENE.yaml [--out DIR] [--set key.path=value]... [--no-render] [--quiet]\n"
    "  sawtooth check SCENE.yaml [--set key.path=value]...\n"
    "  sawtooth sweep SCENE.yaml [--jobs N] [--out DIR] [--slurm FILE] [--parallel FILE] [--dry-run]\n"
    "                 [--aggregate-only] [--set key.path=value]...\n"
    "  sawtooth figures [--quick] [--only fig5[,fig8]] [--jobs N] [--out outputs/paper]\n"
    "  sawtooth tradeoff [SCENE.yaml] [--quick] [--out DIR] [--resume]\n"
    "  sawtooth bench [--json] [--threads N] [--steps S] [--integrator verlet|gear5] [--planar] [--sizes 500,1000]\n"
    "  sawtooth bench-render [--json]\n"
    "  sawtooth render STATE.csv --scene SCENE.yaml --out FILE.png [--width W --height H --frame lab|container]\n"
    "  sawtooth plot SERIES.csv [MORE.csv...] --y COLUMN --out FILE.png|.svg|.pdf [--labels a,b]\n"
    "  sawtooth panel A.png B.png ... --cols N --out FILE.png\n"
    "  sawtooth compare A.png B.png [--tolerance N] [--diff DIFF.png]\n"
    "  sawtooth --help | --version\n"
    "\n"
    "exit codes: 0 ok, 1 images differ (compare), 2 bad input, 3 numerical abort, 4 an output cannot be\n"
    "written, 70 internal error, 130/143 interrupted (docs/EXIT_CODES.md)\n"
    "outputs of run (default outputs/<scene name>/): run.json, series.csv, particles_final.csv,\n"
    "particles_<t>.csv, movie.mp4, q.png/.svg, dx_cm.png/.svg, snapshot_<t>.png\n";

// Exit codes: this table, docs/EXIT_CODES.md and the help text say the same. Commands return 0, 1
// (compare: images differ), 3 (numerical abort) or 130/143 themselves and throw every error; the
// mapping from error to code is here and nowhere else.
//
//   code  meaning                                   raised as
//   0     success
//   1     compare: the images differ                 returned by compare
//   2     bad input                                   UsageError (bad command line, usage printed),
//                                                     SceneError (scene file or --set), ParticleCsvError
//                                                     (a particle state file), SimError (a scene the
//                                                     solver cannot set up), std::invalid_argument /
//                                                     std::out_of_range, and any other std::runtime_error
//                                                     (an input file that cannot be read or used: the
//                                                     message names it); check's REFUSED verdict
//   3     numerical abort (run), failed runs (sweep)  returned by the command
//   4     an output cannot be written                 IoError, std::filesystem::filesystem_error
//   70    internal error (a bug: please report it)    any other std::exception (std::bad_alloc,
//                                                     std::logic_error), or an exception of no known type
//   130   stopped by SIGINT, outputs valid            returned by run / sweep
//   143   stopped by SIGTERM, outputs valid           returned by run
enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 2,
  kExitOutput = 4,
  kExitInternal = 70,
  kUnknownCommand = -1,  // dispatch's answer for a command it does not know (main exits with 2)
};

int dispatch(const std::string& cmd, const std::vector<std::string>& args) {
  if (cmd == "run") return saw::runRunCommand(args);
  if (cmd == "check") return saw::runCheckCommand(args);
  if (cmd == "sweep") return saw::runSweepCommand(args);
  if (cmd == "figures") return saw::runFiguresCommand(args);
  if (cmd == "tradeoff") return saw::runTradeoffCommand(args);
  if (cmd == "bench") return saw::runBenchCommand(args);
  if (cmd == "bench-render") {
    for (const std::string& a : args)
      if (a != "--json") throw saw::UsageError("unknown argument '" + a + "'", "sawtooth bench-render [--json]");
    return saw::runRenderBench(!args.empty());
  }
  if (cmd == "render") return saw::runRenderCommand(args);
  if (cmd == "plot") return saw::runPlotCommand(args);
  if (cmd == "panel") return saw::runPanelCommand(args);
  if (cmd == "compare") return saw::runCompareCommand(args);
  return kUnknownCommand;
}

int report(const std::string& cmd, const char* what, int code) {
  std::fprintf(stderr, "sawtooth %s: error: %s\n", cmd.c_str(), what);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fprintf(stderr, "%s", kHelp);
    return kExitBadInput;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::printf("%s", kHelp);
    return kExitOk;
  }
  if (cmd == "--version") {
    std::printf("sawtooth %s\n", SAWTOOTH_VERSION);
    return kExitOk;
  }
  // Most specific first: IoError and filesystem_error are runtime_errors, UsageError is one too.
  try {
    const int code = dispatch(cmd, args);
    if (code != kUnknownCommand) return code;
    std::fprintf(stderr, "sawtooth: unknown command '%s'\n\n%s", cmd.c_str(), kHelp);
    return kExitBadInput;
  } catch (const saw::UsageError& e) {
    report(cmd, e.what(), kExitBadInput);
    std::string usage = e.usage;
    if (!usage.empty() && usage.back() != '\n') usage += '\n';
    if (!usage.empty()) std::fprintf(stderr, "%s%s", usage.rfind("usage", 0) == 0 ? "" : "usage: ", usage.c_str());
    return kExitBadInput;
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
  } catch (const std::exception& e) {
    return report(cmd, (std::string("internal error: ") + e.what()).c_str(), kExitInternal);
  } catch (...) {
    return report(cmd, "internal error: an exception of unknown type", kExitInternal);
  }
}
