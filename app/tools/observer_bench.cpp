#include "app/tools/observer_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "app/cli/cli_args.h"
#include "app/cli/usage_error.h"
#include "app/run/field_files.h"
#include "app/run/field_observer.h"
#include "app/tools/bench_command.h"
#include "sim/bed_observables.h"
#include "sim/coarse_grain.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace saw {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Microseconds per call of f, over `calls` calls.
template <class F>
double perCall(int calls, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) f();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / calls;
}

struct ObserverCosts {
  int n = 0;
  double step = 0, sample = 0, bed = 0, field = 0, files = 0;  // microseconds per call (medians)
  double single = 0, recorded = 0;  // one step alone, without and with the contact list recorded
  long contacts = 0;                // in the recorded list
};

ObserverCosts measure(int n, int rounds) {
  Scene s = benchScene(n, Integrator::Verlet, Dimension::Slab, 1);
  s.output.fields.every = 0.05;
  World w(s, InitialFill::RandomLattice);
  w.advanceTo(0.05);  // settled, then shaken: the measured state is a driven bed
  const Real d = sceneMeanDiameter(s);
  FieldSums sums;
  sums.reset(gridOver(s.container.length(), s.container.height, s.output.fields.cell * d), s.container.gap, false);
  std::vector<double> step, sample, bed, field, files, single, recorded;
  // Interleaved: each round measures every item once, so a slow spell of the machine hits all alike.
  for (int r = 0; r < rounds; ++r) {
    w.setContactRecording(false);  // a scene without the stress field
    step.push_back(perCall(1, [&] { w.advanceSteps(200); }) / 200);
    single.push_back(perCall(20, [&] { w.advanceSteps(1); }));
    w.setContactRecording(true);  // each call's one step is its last: recorded, so the frame has contacts
    recorded.push_back(perCall(20, [&] { w.advanceSteps(1); }));
    sample.push_back(perCall(20, [&] { (void)w.sample(); }));
    bed.push_back(perCall(20, [&] {
      Sample x;
      const FrameView f = w.frame({});
      sampleBedState(x, f, s.output.mixingCell * meanDiameter(f));
    }));
    field.push_back(perCall(5, [&] { coarseGrain(w.frame({}), s.output.fields.width * d, sums); }));
    const Fields f = deriveFields(sums);
    files.push_back(perCall(5, [&] {
      (void)fieldVtiText(f, s.output.fields.quantities, s.container.gap, {w.time()}, true);
      (void)fieldCsvText(f, s.output.fields.quantities, "bench");
    }));
  }
  if (w.aborted()) throw SimError("the bench run stopped: " + w.abortReason());
  return {static_cast<int>(w.particles().size()), median(step), median(sample), median(bed), median(field), median(files),
          median(single), median(recorded), static_cast<long>(w.frame({}).contacts.size())};
}

}  // namespace

int runObserverBenchCommand(const std::vector<std::string>& args) {
  CliArgs p;
  std::vector<int> sizes = {500, 2000};
  int rounds = 15;
  try {
    p = parseCliArgs(args, {"--sizes", "--rounds"}, {});
    if (!p.positional.empty()) throw std::invalid_argument("unexpected argument '" + p.positional[0] + "'");
    rounds = static_cast<int>(integerOption("--rounds", p.value("--rounds", "15"), 1, 1000));
    if (p.options.count("--sizes")) {
      sizes.clear();
      for (const std::string& item : splitCommaList(p.value("--sizes", "")))
        sizes.push_back(static_cast<int>(integerOption("--sizes", item, 2, 10000000)));
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // Shares at the default schedules: a sample every 0.01 s and a field frame every 0.05 s, dt = 1e-5 s.
  constexpr double kStepsPerSample = 1000, kStepsPerFrame = 5000;
  std::printf("sawtooth bench-observers: bench scene, dt = 1e-5 s, 1 thread, medians of %d interleaved rounds\n",
              rounds);
  std::printf("%7s %10s %12s %12s %13s %13s %14s %14s\n", "N", "step [us]", "sample [us]", "bed [us]",
              "field [us]", "files [us]", "bed/0.01 s", "fields/0.05 s");
  std::vector<ObserverCosts> costs;
  for (int n : sizes) {
    const ObserverCosts& c = costs.emplace_back(measure(n, rounds));
    std::printf("%7d %10.1f %12.1f %12.1f %13.1f %13.1f %13.3f%% %13.3f%%\n", c.n, c.step, c.sample, c.bed, c.field,
                c.files, 100 * c.bed / (kStepsPerSample * c.step), 100 * (c.field + c.files) / (kStepsPerFrame * c.step));
  }
  std::printf("\n%7s %13s %15s %10s\n", "N", "1 step [us]", "recorded [us]", "contacts");
  for (const ObserverCosts& c : costs) std::printf("%7d %13.1f %15.1f %10ld\n", c.n, c.single, c.recorded, c.contacts);
  std::printf("sample: World::sample (every series.csv column); bed: its bed-state part; field: one coarse-grained\n"
              "frame (1 d grid, 0.5 d kernel) with its contact stress; files: encoding its .vti and .csv (no disk\n"
              "write); shares: of the steps between two calls at the default sample interval and at\n"
              "output.fields.every = 0.05 s. step: contacts not recorded (a scene without the stress field);\n"
              "1 step / recorded: one step alone, without and with its contact list recorded (the step before\n"
              "each field frame of a scene with the stress).\n");
  return 0;
}

}  // namespace saw
