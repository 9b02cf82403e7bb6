// The candidate settings of the speed/accuracy study (docs/TRADEOFF.md) and the Pareto front over them.
// A candidate is one point of integrator x steps per collision (or a fixed dt) x stiffness cap x model
// dimension x damping mode. Its dt follows from the steps per collision through the Hertz contact time
// of the shortest contact at the expected impact speed, with the cap applied (docs/MODEL.md §2.4, §2.6):
// dt = min over contact types of t_c(v_impact) / N.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.h"

namespace saw {

struct TradeoffCandidate {
  Integrator integrator = Integrator::Gear5;
  Real stepsPerCollision = 20;  // nominal N; ignored when fixedDt > 0
  Real fixedDt = 0;             // > 0: this dt (e.g. the paper's 1e-5 s); N then follows from it
  Real stiffnessCap = 0;        // E'_cap [Pa]; 0 = real moduli
  Dimension dimension = Dimension::Slab;
  DampingMode damping = DampingMode::PaperCalibrated;
  bool reference = false;       // the converged setting every error is measured against

  // File-safe, unique label: "gear5_n20_cap6.6e9_slab_cal", "verlet_dt1e-05_real_planar_tsuji".
  std::string name() const;
};

// The scene a candidate runs: the base scene with the candidate's solver and model switches and its
// dt. Runs below 5 steps per collision are allowed (allowUnresolved) so the study can record them.
Scene candidateScene(const Scene& base, const TradeoffCandidate& c);

// Shortest elastic Hertz contact time over all contact types of the scene at its expected impact
// speed, with the scene's stiffness cap and dimension (plates count only in the slab model) [s].
Real shortestContactTime(const Scene& scene);

// dt for a candidate: fixedDt, or shortestContactTime / stepsPerCollision.
Real candidateDt(const Scene& base, const TradeoffCandidate& c);
// A-priori steps per shortest collision at the candidate's dt.
Real candidateStepsPerCollision(const Scene& base, const TradeoffCandidate& c);

// The converged reference: gear5, 100 steps per shortest collision, real moduli, slab, the base
// scene's damping mode (paper_calibrated by default).
TradeoffCandidate referenceCandidate();

// The study grid. Full: the core sweep {gear5, verlet} x N {5, 10, 20, 50} x cap {real, 6.6e9, 1.2e9,
// 1.2e8, 2e7} (slab, paper_calibrated; pruned, see the .cpp), the paper's dt = 1e-5 s at every cap
// (unresolved where the cap is high), and the planar model and Tsuji damping on the softened settings
// (N = 20 at 6.6e9; N = 10, 20 at 1.2e8 and 2e7). Quick: a handful of those for a smoke test. No
// duplicates; the reference is not in the list.
std::vector<TradeoffCandidate> tradeoffGrid(bool quick);

// Indices of the points on the lower-left Pareto front of (cost, error), both to be minimised: a
// point is on the front when no other point has cost <= and error <= with one of them strictly less.
// Points with a non-finite cost or error are never on the front. Sorted by increasing cost.
std::vector<std::size_t> paretoFront(const std::vector<double>& cost, const std::vector<double>& error);

}  // namespace saw
