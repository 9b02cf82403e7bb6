#include "app/tools/bench_against.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/cli/exit_codes.h"
#include "app/cli/command_usage.h"
#include "app/report/json_table.h"
#include "app/report/statistics.h"
#include "app/report/table.h"
#include "app/run/output_files.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "app/studies/validate_runs.h"
#include "app/tools/bench_command.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

double at(const std::vector<double>& v, std::size_t k) { return k < v.size() ? v[k] : kNotANumber; }

// One row of the table: a round (round >= 1) or the medians (round 0).
std::vector<TableCell> rowCells(int n, const std::string& round, double l1, double l2, double s1, double s2) {
  return {numberCell(n),         textCell(round),       numberCell(l1 / 1e6), numberCell(l2 / 1e6),
          numberCell(s1 / 1e6),  numberCell(s2 / 1e6),  numberCell(s1 / l1),  numberCell(s2 / l2),
          numberCell(s2 / s1)};
}

Table speedTable(const std::vector<SpeedRow>& rows) {
  Table t;
  const NumberFormat rate = fixedDigits(2), ratio = fixedDigits(2);
  t.columns = {{"n", "N", fixedDigits(0)},
               {"round", "round", {}},
               {"liggghts_1_rank", "LIGGGHTS 1 rank", rate},
               {"liggghts_2_ranks", "LIGGGHTS 2 ranks", rate},
               {"sawtooth_1_thread", "Sawtooth 1 thread", rate},
               {"sawtooth_2_threads", "Sawtooth 2 threads", rate},
               {"ratio_1_core", "Sawtooth / LIGGGHTS, 1 core", ratio},
               {"ratio_2_cores", "Sawtooth / LIGGGHTS, 2 cores", ratio},
               {"sawtooth_2_over_1", "Sawtooth 2 / 1 threads", ratio}};
  for (const SpeedRow& r : rows) {
    const std::size_t rounds = r.sawtooth1.size();
    for (std::size_t k = 0; k < rounds; ++k)
      t.addRow(rowCells(r.n, std::to_string(k + 1), at(r.liggghts1, k), at(r.liggghts2, k), at(r.sawtooth1, k),
                        at(r.sawtooth2, k)));
    t.addRow(rowCells(r.n, "median", stats::median(r.liggghts1), stats::median(r.liggghts2),
                      stats::median(r.sawtooth1), stats::median(r.sawtooth2)));
    // The median rows are what a claim quotes; each round's ratio shows how far the host let them move.
    t.rows.back()[1].strong = true;
  }
  return t;
}

// The smallest per-round ratio of the one-core columns over every size: the goal's "every round" bound.
double smallestRoundRatio(const std::vector<SpeedRow>& rows) {
  double lo = kNotANumber;
  for (const SpeedRow& r : rows)
    for (std::size_t k = 0; k < r.sawtooth1.size(); ++k) {
      const double q = at(r.sawtooth1, k) / at(r.liggghts1, k);
      if (std::isfinite(q) && !(q >= lo)) lo = q;
    }
  return lo;
}

}  // namespace

std::string benchAgainstTable(const std::vector<SpeedRow>& rows, const BenchAgainstOptions& o,
                              const std::string& measuredOn) {
  std::string text = "sawtooth bench --against liggghts: " +
                     (o.scene.empty() ? std::string("the bench scene (LIGGGHTS peer scene), dt = 1e-5 s") : o.scene) + ", " +
                     std::to_string(o.steps) + " steps per measurement from the same exported beads, " +
                     std::to_string(o.rounds) + " interleaved rounds; measured " + measuredOn + "\n";
  text += "Million particle-steps per wall second. LIGGGHTS runs the exported deck (`tangential history` where "
          "the scene has the paper's laws); its rate is from its loop time, set-up excluded.\n\n";
  text += markdownTable(speedTable(rows));
  text += "\nSmallest one-core ratio of any round: " + formatNumber(smallestRoundRatio(rows), fixedDigits(2)) + "\n";
  return text;
}

int runBenchAgainstLiggghts(const BenchAgainstOptions& o) {
  const std::string liggghts = findOnPath("liggghts"), mpirun = findOnPath("mpirun");
  if (liggghts.empty()) {
    std::fprintf(stderr, "%sliggghts is not on PATH: install the Debian package liggghts (and openmpi-bin for 2 ranks)\n",
                 errorPrefix("bench").c_str());
    return kExitBadInput;
  }
  fs::create_directories(o.outDir);
  // The bench scene as a scene file, so `export liggghts` exports what `bench` measures; the size's bead
  // counts and cell height are set per size by the speed measurement.
  std::string scenePath = fs::absolute(o.outDir).string() + "/bench_scene.json";
  if (o.scene.empty())
    writeFileAtomic(scenePath, resolvedSceneJson(benchScene(o.sizes.front(), Integrator::Verlet, Dimension::Slab, 1)) + "\n");
  else
    scenePath = fs::absolute(o.scene).string();
  try {
    readScene(scenePath, o.sets);  // a bad --set is the user's: say so before anything runs
  } catch (const SceneError& e) {
    std::fprintf(stderr, "%s%s\n", errorPrefix("bench").c_str(), e.what());
    return kExitBadInput;
  }
  SpeedSetup su;
  su.scenePath = scenePath;
  su.outDir = fs::absolute(o.outDir).string();
  su.sets = o.sets;
  su.sizes = o.sizes;
  su.steps = o.steps;
  su.rounds = o.rounds;
  su.liggghts = liggghts;
  su.mpirun = mpirun;
  su.command = "bench";
  if (!o.scene.empty()) {
    // A user's scene keeps its cell; without --sizes it is measured at its own bead count.
    su.keepHeight = true;
    if (!o.sizesGiven) {
      const Scene s = readScene(scenePath, o.sets);
      int total = 0;
      for (const Species& sp : s.species) total += sp.count;
      su.sizes = {total};
    }
  }
  // A bench measures now: the cache the validation study keeps is not reused.
  fs::remove(su.outDir + "/speed/speed.json");
  std::string measuredOn;
  std::vector<SpeedRow> rows;
  try {
    rows = measureSpeed(su, measuredOn);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s%s\n", errorPrefix("bench").c_str(), e.what());
    return kExitNumericalAbort;  // docs/EXIT_CODES.md: "bench: a benchmark run stopped"
  }
  if (o.json) {
    nlohmann::ordered_json j = {{"measured", measuredOn}, {"steps", o.steps}, {"rounds", o.rounds},
                                {"rows", jsonTable(speedTable(rows))}};
    std::printf("%s\n", j.dump(1).c_str());
  } else {
    std::printf("%s", benchAgainstTable(rows, o, measuredOn).c_str());
  }
  return kExitOk;
}

}  // namespace saw
