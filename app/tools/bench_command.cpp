#include "app/tools/bench_command.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/cli/command_usage.h"
#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/run/cpu_clock.h"
#include "app/scene/enum_names.h"
#include "app/scene/units.h"
#include "app/tools/bench_against.h"
#include "app/tools/bench_scale.h"
#include "app/cli/usage_error.h"
#include "render/render_bench.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace saw {

Scene benchScene(int nBeads, Integrator integrator, Dimension dimension, int threads) {
  Scene s = paperDefaultScene();
  s.name = "bench";
  s.species[0].count = nBeads / 2;
  s.species[1].count = nBeads - nBeads / 2;
  // Softened moduli of the peer deck (the real ones are unstable at dt = 1e-5 s, docs/MODEL.md §2.4).
  s.species[0].youngs = 1e10;
  s.species[1].youngs = 1e9;
  // Peer deck: walls of the steel-like type 3 (E = 1e10, nu = 0.276), friction 0.4 everywhere.
  s.container.wallYoungs = 1e10;
  s.container.wallPoisson = 0.276;
  s.container.height = nBeads <= 2000 ? 0.20 : 0.40;
  s.container.left.enabled = s.container.right.enabled = false;
  for (Species& sp : s.species) sp.wallStatic = sp.wallDynamic = sp.plateStatic = sp.plateDynamic = 0.4;
  s.friction.pairDynamic = {{0.4, 0.4}, {0.4, 0.4}};
  s.model.damping = DampingMode::Tsuji;  // LIGGGHTS' Hertz damping (docs/MODEL.md §1.4)
  s.solver.integrator = integrator;
  s.solver.dt = 1e-5;
  s.solver.threads = threads;
  s.solver.settleTime = 0.15;
  s.drive = {DriveDirection::Horizontal, 15, 5e-3};
  s.model.dimension = dimension;
  return s;
}

namespace {

struct BenchRow {
  int n = 0;
  double particleStepsPerSecond = 0, wall = 0;
  double cpuParticleStepsPerSecond = 0;  // per second of process CPU time: robust on a shared machine
  StageProfile profile;
  long steps = 0;
  long builds = 0;  // neighbour-list builds during the measured steps
  std::string abortReason;  // the run stopped: its rate means nothing
};

BenchRow measure(int n, Integrator integ, Dimension dim, int threads, long steps) {
  World w(benchScene(n, integ, dim, threads), InitialFill::RandomLattice);
  // Settle, then shake for 0.05 s so the measured steps see a driven bed (the peer deck warms up too).
  w.advanceTo(0.05);
  const StageProfile before = w.profile();
  const long buildsBefore = w.diagnostics().neighbourBuilds;
  const double cpu0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  w.advanceSteps(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = processCpuSeconds() - cpu0;
  BenchRow r;
  r.n = static_cast<int>(w.particles().size());
  r.wall = wall;
  r.steps = steps;
  if (w.aborted()) r.abortReason = w.abortReason();
  r.builds = w.diagnostics().neighbourBuilds - buildsBefore;
  r.particleStepsPerSecond = r.n * static_cast<double>(steps) / wall;
  // With T threads the CPU time is ~T x the wall time; scale back so both columns mean "per second".
  r.cpuParticleStepsPerSecond = r.n * static_cast<double>(steps) * threads / cpu;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    r.profile.seconds[s] = w.profile().seconds[s] - before.seconds[s];
  return r;
}

struct BenchOptions {
  bool json = false;
  int threads = 1;
  long steps = 10000;
  Integrator integ = Integrator::Verlet;
  Dimension dim = Dimension::Slab;
  std::vector<int> sizes = {500, 1000, 2000, 4000};
  // --against liggghts: the comparison with LIGGGHTS (app/tools/bench_against.h).
  bool againstLiggghts = false;
  bool scale = false;  // --scale: N = 10^3 ... 10^6 in a widened cell (app/tools/bench_scale.h)
  int rounds = 3;
  std::string outDir = "outputs/bench-liggghts";
  std::vector<std::string> sets;
  std::string scene;  // --against: a scene file instead of the bench scene
  double gap = 0;     // --scale --gap: a layered box of this gap [m]; 0: the bench cell's
  bool sizesGiven = false;
};

// The options of `sawtooth bench`. Throws std::invalid_argument naming the bad argument.
BenchOptions parseBenchArgs(const std::vector<std::string>& rawArgs) {
  BenchOptions o;
  const CliArgs args = parseCliArgs(
      rawArgs, {"--threads", "--steps", "--integrator", "--sizes", "--against", "--rounds", "--out", "--set", "--scene", "--gap"},
      {"--json", "--planar", "--scale"});
  if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
  o.json = args.has("--json");
  if (args.options.count("--against") && args.has("--scale"))
    throw std::invalid_argument("--against and --scale are two benchmarks: give one");
  if (args.options.count("--against")) {
    const std::string peer = args.value("--against", "");
    if (peer != "liggghts") throw std::invalid_argument("--against expects liggghts, found '" + peer + "'");
    o.againstLiggghts = true;
    // Both codes run 2 ranks / threads besides 1; the integrator and model are the scene's (--set them).
    for (const char* own : {"--threads", "--integrator", "--planar"})
      if (args.options.count(own) || args.has(own))
        throw std::invalid_argument(std::string(own) + " is not an option of --against liggghts, which measures 1 and 2 "
                                                       "threads and takes the model from the scene (use --set)");
  } else if (args.has("--scale")) {
    o.scale = true;
    for (const char* own : {"--integrator", "--planar"})
      if (args.options.count(own) || args.has(own))
        throw std::invalid_argument(std::string(own) + " is not an option of --scale, which measures the bench scene's "
                                                       "slab with velocity Verlet");
    if (!args.options.count("--sizes")) o.sizes = {1000, 10000, 100000, 1000000};
  }
  if (!o.againstLiggghts) {
    for (const char* only : {"--rounds", "--out", "--set", "--scene"})
      if (args.options.count(only)) throw std::invalid_argument(std::string(only) + " needs --against liggghts");
  }
  if (args.options.count("--gap")) {
    if (!o.scale) throw std::invalid_argument("--gap needs --scale");
    const std::string g = args.value("--gap", "");
    try {
      o.gap = parseQuantity(g, Quantity::Length);
    } catch (const QuantityError&) {
      throw std::invalid_argument("--gap expects a length (e.g. 60 mm), found '" + g + "'");
    }
    if (!(o.gap >= 0.012) || o.gap > 10)
      throw std::invalid_argument("--gap expects a layered box's gap, at least 2 bead diameters (12 mm) and at most "
                                  "10 m, found '" + g + "'");
  }
  o.scene = args.value("--scene", "");
  o.sizesGiven = args.options.count("--sizes") > 0;
  o.rounds = static_cast<int>(integerOption("--rounds", args.value("--rounds", "3"), 1, 1000));
  o.outDir = args.value("--out", o.outDir);
  o.sets = args.all("--set");
  o.dim = args.has("--planar") ? Dimension::Planar : Dimension::Slab;
  o.threads = static_cast<int>(integerOption("--threads", args.value("--threads", "1"), 1, 1024));
  o.steps = integerOption("--steps", args.value("--steps", o.scale ? "200" : "10000"), 1, 1000000000);
  const std::string integrator = args.value("--integrator", nameOf(Integrator::Verlet));
  const std::optional<Integrator> integ = parse<Integrator>(integrator);
  if (!integ)
    throw std::invalid_argument("--integrator expects " + wordList(wordsOf<Integrator>()) + ", found '" +
                                integrator + "'");
  o.integ = *integ;
  if (args.options.count("--sizes")) {
    o.sizes.clear();
    for (const std::string& item : splitCommaList(args.value("--sizes", "")))
      o.sizes.push_back(static_cast<int>(integerOption("--sizes", item, 2, 10000000)));
    if (o.sizes.empty()) throw std::invalid_argument("--sizes expects a comma-separated list of bead counts");
  }
  return o;
}

void printBenchJson(const std::vector<BenchRow>& rows, int threads) {
  std::printf("[\n");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const BenchRow& r = rows[k];
    std::printf("  {\"n_beads\": %d, \"particle_steps_per_s\": %.0f, \"cpu_particle_steps_per_s\": %.0f, "
                "\"steps\": %ld, \"threads\": %d, \"wall_s\": %.4f, \"neighbour_builds\": %ld",
                r.n, r.particleStepsPerSecond, r.cpuParticleStepsPerSecond, r.steps, threads, r.wall, r.builds);
    for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
      std::printf(", \"%s_s\": %.4f", kStageNames[s], r.profile.seconds[s]);
    std::printf("}%s\n", k + 1 < rows.size() ? "," : "");
  }
  std::printf("]\n");
}

void printBenchTable(const std::vector<BenchRow>& rows, const BenchOptions& o) {
  std::printf("sawtooth bench: LIGGGHTS peer scene, dt = 1e-5 s, %ld steps, %d thread(s), %s, %s\n",
              o.steps, o.threads, nameOf(o.integ), nameOf(o.dim));
  std::printf("%7s %14s %14s", "N", "M p-steps/s", "(CPU-time)");
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) std::printf(" %11s", kStageNames[s]);
  std::printf(" %11s\n", "steps/build");
  for (const BenchRow& r : rows) {
    std::printf("%7d %14.2f %14.2f", r.n, r.particleStepsPerSecond / 1e6, r.cpuParticleStepsPerSecond / 1e6);
    const double tot = r.profile.total();
    for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
      std::printf(" %10.1f%%", tot > 0 ? 100 * r.profile.seconds[s] / tot : 0);
    std::printf(" %11.0f\n", r.builds > 0 ? static_cast<double>(r.steps) / r.builds : 0.0);
  }
}

}  // namespace

int runBenchCommand(const std::vector<std::string>& args) {
  std::optional<BenchOptions> o;
  try {
    o = parseBenchArgs(args);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (o->scale)
    return runBenchScale({.sizes = o->sizes, .steps = o->steps, .threads = o->threads, .json = o->json, .gap = o->gap});
  if (o->againstLiggghts)
    return runBenchAgainstLiggghts(
        {.sizes = o->sizes, .steps = o->steps, .rounds = o->rounds, .outDir = o->outDir, .sets = o->sets, .json = o->json,
         .scene = o->scene, .sizesGiven = o->sizesGiven});
  std::vector<BenchRow> rows;
  for (int n : o->sizes) {
    try {
      rows.push_back(measure(n, o->integ, o->dim, o->threads, o->steps));
    } catch (const SimError& e) {
      // The bench scene's cell (0.20 m, or 0.40 m above 2000 beads) holds a bounded number of beads.
      throw SimError("--sizes " + std::to_string(n) + ": " + e.what());
    }
    if (!rows.back().abortReason.empty()) {
      std::fprintf(stderr, "%sthe N = %d run stopped, so it has no rate: %s\n", errorPrefix("bench").c_str(), n,
                   rows.back().abortReason.c_str());
      return kExitNumericalAbort;
    }
  }
  if (o->json) printBenchJson(rows, o->threads);
  else printBenchTable(rows, *o);
  return kExitOk;
}

int runBenchRenderCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  try {
    args = parseCliArgs(rawArgs, {}, {"--json"});
    if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return runRenderBench(args.has("--json"));
}

}  // namespace saw
