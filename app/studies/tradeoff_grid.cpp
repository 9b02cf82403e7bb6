#include "app/studies/tradeoff_grid.h"
#include "app/cli/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <set>

#include "app/scene/enum_names.h"
#include "sim/contact_params.h"
#include "sim/stability.h"

namespace saw {
namespace {

// "6.6e+09" -> "6.6e9", "1e-05" -> "1e-5": short and file-safe.
std::string shortNumber(double v) {
  std::string s = printfNumber("%.3g", v);
  for (const char* from : {"e+0", "e+", "e-0"}) {
    const auto p = s.find(from);
    if (p != std::string::npos) {
      s.replace(p, std::string(from).size(), std::string(from) == "e-0" ? "e-" : "e");
      break;
    }
  }
  return s;
}

const char* dampingShort(DampingMode m) {
  switch (m) {
    case DampingMode::PaperLiteral: return "lit";
    case DampingMode::PaperCalibrated: return "cal";
    case DampingMode::Tsuji: return "tsuji";
    case DampingMode::Liggghts: return "liggghts";
  }
  return "?";
}

}  // namespace

std::string TradeoffCandidate::name() const {
  std::string n = reference ? "reference_" : "";
  n += nameOf(integrator);
  n += fixedDt > 0 ? "_dt" + shortNumber(fixedDt) : "_n" + shortNumber(stepsPerCollision);
  n += stiffnessCap > 0 ? "_cap" + shortNumber(stiffnessCap) : "_real";
  n += std::string("_") + nameOf(dimension) + "_" + dampingShort(damping);
  return n;
}

Real shortestContactTime(const Scene& scene) {
  Scene s = scene;
  s.solver.dt = 1;  // only the contact times are used
  // t_c is the elastic Hertz time, independent of damping; paper_literal needs no calibration
  // integral, which makes the table cheap to build.
  s.model.damping = DampingMode::PaperLiteral;
  const StabilityReport r = assessStability(s, buildContactTable(s));
  const PairStability* w = r.worst();
  return w ? w->contactTime : std::numeric_limits<Real>::infinity();
}

Scene candidateScene(const Scene& base, const TradeoffCandidate& c) {
  Scene s = base;
  s.solver.integrator = c.integrator;
  s.solver.stiffnessCap = c.stiffnessCap;
  s.model.dimension = c.dimension;
  s.model.damping = c.damping;
  s.solver.allowUnresolved = true;  // the study records unresolved runs instead of refusing them
  s.solver.dt = c.fixedDt > 0 ? c.fixedDt : shortestContactTime(s) / c.stepsPerCollision;
  return s;
}

Real candidateDt(const Scene& base, const TradeoffCandidate& c) { return candidateScene(base, c).solver.dt; }

Real candidateStepsPerCollision(const Scene& base, const TradeoffCandidate& c) {
  const Scene s = candidateScene(base, c);
  return shortestContactTime(s) / s.solver.dt;
}

TradeoffCandidate referenceCandidate() {
  TradeoffCandidate r;
  r.integrator = Integrator::Gear5;
  r.stepsPerCollision = 100;
  r.stiffnessCap = 0;
  r.dimension = Dimension::Slab;
  r.damping = DampingMode::PaperCalibrated;
  r.reference = true;
  return r;
}

std::vector<TradeoffCandidate> tradeoffGrid(bool quick) {
  std::vector<TradeoffCandidate> out;
  std::set<std::string> seen;
  auto add = [&](Integrator in, Real n, Real fixedDt, Real cap, Dimension dim, DampingMode damp) {
    TradeoffCandidate c;
    c.integrator = in;
    c.stepsPerCollision = n;
    c.fixedDt = fixedDt;
    c.stiffnessCap = cap;
    c.dimension = dim;
    c.damping = damp;
    if (seen.insert(c.name()).second) out.push_back(c);
  };
  const Integrator integrators[] = {Integrator::Gear5, Integrator::Verlet};
  const Dimension slab = Dimension::Slab, planar = Dimension::Planar;
  const DampingMode cal = DampingMode::PaperCalibrated, tsuji = DampingMode::Tsuji;
  if (quick) {
    // One of each kind: resolved real moduli, softened, the paper's unresolved dt, planar, Tsuji.
    add(Integrator::Gear5, 20, 0, 0, slab, cal);
    add(Integrator::Verlet, 10, 0, 6.6e9, slab, cal);
    add(Integrator::Verlet, 0, 1e-5, 0, slab, cal);
    add(Integrator::Gear5, 10, 0, 2e7, planar, cal);
    add(Integrator::Verlet, 20, 0, 1.2e8, slab, tsuji);
    return out;
  }
  // Core sweep: integrator x steps per collision x stiffness cap (docs/MODEL.md §2.6 table), pruned where a
  // point costs much and teaches little: real moduli at N = 50 only with gear5 (half the reference's
  // cost; Verlet's bias there is known, §2.3), and 1.2e9 (same dt as 6.6e9) only up to N = 20.
  const Real caps[] = {0, 6.6e9, 1.2e9, 1.2e8, 2e7};
  for (Integrator in : integrators)
    for (Real cap : caps)
      for (Real n : {5.0, 10.0, 20.0, 50.0}) {
        if (n == 50 && (cap == 1.2e9 || (cap == 0 && in == Integrator::Verlet))) continue;
        add(in, n, 0, cap, slab, cal);
      }
  // The paper's dt = 1e-5 s at every cap: unresolved for the stiff ones (run with allowUnresolved).
  for (Integrator in : integrators)
    for (Real cap : caps) add(in, 0, 1e-5, cap, slab, cal);
  // Model switches where users would use them: the cheap, softened settings.
  for (Integrator in : integrators)
    for (DampingMode damp : {cal, tsuji})
      for (Dimension dim : {slab, planar}) {
        // The core sweep has (cal, slab); (tsuji, planar) adds little over its two parents.
        if ((damp == cal) == (dim == slab)) continue;
        add(in, 20, 0, 6.6e9, dim, damp);
        for (Real cap : {1.2e8, 2e7})
          for (Real n : {10.0, 20.0}) add(in, n, 0, cap, dim, damp);
      }
  return out;
}

std::vector<std::size_t> paretoFront(const std::vector<double>& cost, const std::vector<double>& error) {
  const std::size_t n = std::min(cost.size(), error.size());
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(cost[i]) || !std::isfinite(error[i])) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j) {
      if (j == i || !std::isfinite(cost[j]) || !std::isfinite(error[j])) continue;
      const bool noWorse = cost[j] <= cost[i] && error[j] <= error[i];
      const bool better = cost[j] < cost[i] || error[j] < error[i];
      dominated = noWorse && better;
    }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    return cost[a] != cost[b] ? cost[a] < cost[b] : error[a] < error[b];
  });
  return front;
}

}  // namespace saw
