// The `sawtooth` command line: a thin dispatcher to the command implementations in app/.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "app/bench_command.h"
#include "app/figures_command.h"
#include "app/render_commands.h"
#include "app/run_command.h"
#include "app/sweep_command.h"
#include "app/tradeoff_command.h"
#include "render/render_bench.h"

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
    "exit codes: 0 ok, 1 images differ (compare), 2 bad input, 3 numerical abort, 130/143 interrupted\n"
    "outputs of run (default outputs/<scene name>/): run.json, series.csv, particles_final.csv,\n"
    "particles_<t>.csv, movie.mp4, q.png/.svg, dx_cm.png/.svg, snapshot_<t>.png\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fprintf(stderr, "%s", kHelp);
    return 2;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::printf("%s", kHelp);
    return 0;
  }
  if (cmd == "--version") {
    std::printf("sawtooth %s\n", SAWTOOTH_VERSION);
    return 0;
  }
  // The commands report bad input themselves (exit 2); this is the net for anything they let through,
  // so that no input ends in std::terminate.
  try {
    if (cmd == "run") return saw::runRunCommand(args);
    if (cmd == "check") return saw::runCheckCommand(args);
    if (cmd == "sweep") return saw::runSweepCommand(args);
    if (cmd == "figures") return saw::runFiguresCommand(args);
    if (cmd == "tradeoff") return saw::runTradeoffCommand(args);
    if (cmd == "bench") return saw::runBenchCommand(args);
    if (cmd == "bench-render") return saw::runRenderBench(!args.empty() && args[0] == "--json");
    if (cmd == "render") return saw::runRenderCommand(args);
    if (cmd == "plot") return saw::runPlotCommand(args);
    if (cmd == "panel") return saw::runPanelCommand(args);
    if (cmd == "compare") return saw::runCompareCommand(args);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sawtooth %s: error: out of memory\n", cmd.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sawtooth %s: error: %s\n", cmd.c_str(), e.what());
    return 2;
  }
  std::fprintf(stderr, "sawtooth: unknown command '%s'\n\n%s", cmd.c_str(), kHelp);
  return 2;
}
