#include "app/tools/bench_scale.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/cli/command_usage.h"
#include "app/cli/exit_codes.h"
#include "app/report/json_table.h"
#include "app/report/number_format.h"
#include "app/report/table.h"
#include "app/tools/bench_command.h"
#include "sim/world.h"

namespace saw {
namespace {

// The beads the bench scene's cell holds at its 20 cm height, per 10 teeth (43 cm).
constexpr int kBeadsPerTenTeeth = 2000;

// The process's resident set [bytes], from /proc/self/statm (its second field, in pages).
double residentBytes() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(in >> size >> resident)) return NAN;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Table scaleTable(const std::vector<BenchScaleRow>& rows) {
  Table t;
  t.columns = {{"n", "N", fixedDigits(0)},
               {"teeth", "teeth", fixedDigits(0)},
               {"length_m", "cell length [m]", significantDigits(3)},
               {"setup_s", "set-up and warm-up [s]", significantDigits(3)},
               {"ns_per_particle_step", "ns per particle-step", significantDigits(3)},
               {"m_particle_steps_per_s", "M particle-steps/s", significantDigits(3)},
               {"bytes_per_bead", "bytes per bead", fixedDigits(0)},
               {"max_overlap_percent_d", "max overlap [% of d]", significantDigits(2)}};
  for (const BenchScaleRow& r : rows)
    t.addRow({numberCell(r.n), numberCell(r.teeth), numberCell(r.lengthMetres), numberCell(r.setupSeconds),
              numberCell(r.nanosecondsPerParticleStep), numberCell(1e3 / r.nanosecondsPerParticleStep),
              numberCell(r.bytesPerBead), numberCell(100 * r.maxOverlapOverD)});
  return t;
}

}  // namespace

BenchScaleRow measureScale(int n, const BenchScaleOptions& o) {
  Scene s = benchScene(n, Integrator::Verlet, Dimension::Slab, o.threads);
  const double monolayerGap = s.container.gap;
  if (o.gap > 0) s.container.gap = o.gap;
  const long perTen = std::max(1L, std::lround(kBeadsPerTenTeeth * s.container.gap / monolayerGap));
  const int tens = static_cast<int>(std::max(1L, (n + perTen - 1) / perTen));
  s.container.teeth = 10 * tens;
  s.container.height = 0.20;
  s.solver.settleTime = 1;  // the timed steps fall inside settling: the drive stays off
  BenchScaleRow r;
  r.n = n;
  r.teeth = s.container.teeth;
  r.lengthMetres = s.container.length();
  malloc_trim(0);  // the previous size's freed pages back to the system, so the growth is this world's
  const double before = residentBytes();
  const auto t0 = std::chrono::steady_clock::now();
  World w(s, InitialFill::RandomLattice);
  w.advanceSteps(std::lround(o.warmup / s.solver.dt));
  const auto t1 = std::chrono::steady_clock::now();
  r.bytesPerBead = (residentBytes() - before) / n;
  w.advanceSteps(o.steps);
  const auto t2 = std::chrono::steady_clock::now();
  r.setupSeconds = seconds(t0, t1);
  r.nanosecondsPerParticleStep = 1e9 * seconds(t1, t2) / (static_cast<double>(n) * static_cast<double>(o.steps));
  r.maxOverlapOverD = w.diagnostics().maxOverlapOverD;
  if (w.aborted()) r.abortReason = w.abortReason();
  return r;
}

int runBenchScale(const BenchScaleOptions& o) {
  std::vector<BenchScaleRow> rows;
  for (int n : o.sizes) {
    std::fprintf(stderr, "bench: scale: N = %d ...\n", n);
    rows.push_back(measureScale(n, o));
    if (!rows.back().abortReason.empty()) {
      std::fprintf(stderr, "%sthe N = %d run stopped, so it has no rate: %s\n", errorPrefix("bench").c_str(), n,
                   rows.back().abortReason.c_str());
      return kExitNumericalAbort;
    }
  }
  if (o.json) {
    std::printf("%s\n", nlohmann::ordered_json{{"threads", o.threads}, {"steps", o.steps}, {"warmup_s", o.warmup},
                                               {"gap_m", o.gap > 0 ? o.gap : 6.6e-3},
                                               {"rows", jsonTable(scaleTable(rows))}}
                            .dump(1)
                            .c_str());
    return kExitOk;
  }
  const std::string cell = o.gap > 0 ? "a layered box of gap " + formatNumber(1e3 * o.gap, significantDigits(3)) +
                                            " mm, 10 teeth per " + std::to_string(std::lround(kBeadsPerTenTeeth * o.gap / 6.6e-3)) +
                                            " beads"
                                      : "the bench scene widened with N (10 teeth per " + std::to_string(kBeadsPerTenTeeth) +
                                            " beads)";
  std::printf("sawtooth bench --scale: %s, %ld timed steps after %.3g s of falling from the lattice, %d thread(s), "
              "dt = 1e-5 s\n\n",
              cell.c_str(), o.steps, o.warmup, o.threads);
  std::printf("%s", markdownTable(scaleTable(rows)).c_str());
  return kExitOk;
}

}  // namespace saw
