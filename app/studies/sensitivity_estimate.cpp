#include "app/studies/sensitivity_estimate.h"

#include "app/scene/scene_reader.h"
#include "app/run/run_estimate.h"
#include "sim/world.h"

#include <algorithm>

namespace saw {
namespace {

// The scene a child runs: the sweep's frozen scene with the child's own --set arguments.
Scene childScene(const SweepPlan& plan, const ChildRun& c) {
  std::vector<std::string> own;
  for (std::size_t i = 0; i + 1 < c.args.size(); ++i)
    if (c.args[i] == "--set") own.push_back(c.args[i + 1]);
  return readSceneFromString(plan.frozenText, plan.frozenPath, own);
}

double particleSteps(const Scene& s) {
  int beads = 0;
  for (const Species& sp : s.species) beads += sp.count;
  return (s.solver.settleTime + s.solver.duration) / s.solver.dt * beads;
}

// CPU seconds per particle-step of each figure scene, timed on the baseline's first run of it.
std::map<std::string, double> measureRates(const std::vector<SensitivityPoint>& points) {
  std::map<std::string, double> rates;
  for (const SensitivityPoint& pt : points) {
    if (!pt.coords.empty() || !pt.notRun.empty()) continue;
    for (const auto& [stem, s] : pt.ctx.sweeps) {
      if (s.plan.children.empty()) continue;
      const Scene scene = childScene(s.plan, s.plan.children[0]);
      World world(scene, InitialFill::RandomLattice);
      const RunEstimate t = estimateRun(scene, world);
      const double cpuPerStep = t.secondsPerStep * t.cpuShare * t.threads;
      rates[stem] = cpuPerStep / static_cast<double>(std::max<std::size_t>(t.beads, 1));
    }
  }
  return rates;
}

}  // namespace

StudyEstimate estimateStudy(const std::vector<SensitivityPoint>& points) {
  StudyEstimate e;
  e.cpuPerParticleStep = measureRates(points);
  for (bool crossed : {false, true})
    for (const SensitivityPoint& pt : points) {
      if (pt.crossed != crossed || !pt.notRun.empty()) continue;
      for (const auto& [stem, s] : pt.ctx.sweeps)
        for (const ChildRun& c : s.plan.children) {
          StudyRunCost r{pt.folder, stem, c.dir, pt.recorded || runIsDone(c), 0};
          const auto rate = e.cpuPerParticleStep.find(stem);
          if (rate != e.cpuPerParticleStep.end()) r.cpuSeconds = particleSteps(childScene(s.plan, c)) * rate->second;
          e.cpuSeconds += r.cpuSeconds;
          if (!r.done) e.cpuSecondsToRun += r.cpuSeconds;
          e.runs.push_back(r);
        }
    }
  return e;
}

}  // namespace saw
