// The result of one candidate of the speed/accuracy study, its cache file, its error score, and the
// study's outputs: tradeoff.csv, tradeoff.md (table and recommendation), its twin tradeoff.json and pareto.png.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/studies/tradeoff_grid.h"
#include "app/studies/tradeoff_measure.h"

namespace saw {

// Tolerances that make the error score dimensionless: an error at its tolerance scores 1.
constexpr double kRestitutionTolerance = 0.01;  // |Δe|: 1 %, the §2.3 worst case at ~20 steps
constexpr double kOverlapTolerance = 0.01;      // max overlap / d: docs/MODEL.md §2.5 warns above 1 %
// |energy residual| at the end of the run, relative to |W| + D; the tolerance is raised to twice the
// reference's own residual, the floor of the bookkeeping (a rectangle rule on force-time values).
constexpr double kEnergyTolerance = 0.01;

struct TradeoffResult {
  TradeoffCandidate candidate;
  std::string name;
  Real dt = 0;
  Real stepsApriori = 0;        // t_c,min(v_impact) / dt
  bool unresolved = false;      // a-priori < 5 steps: `sawtooth run` refuses it without allowUnresolved
  // Head-on collisions at the expected impact speed, against the reference numerics with the same
  // damping mode (so that only the numerical error is measured).
  std::vector<std::string> pairLabels;
  std::vector<Real> restitution, restitutionRef;
  Real restitutionErrorMax = Sample::kNaN;  // max over pairs |e - e_ref|
  Real dropMaxOverlapOverD = Sample::kNaN;
  bool dropAborted = false;
  // Cell run from the shared initial state.
  bool aborted = false;
  std::string abortReason;
  Real endTime = 0;
  Real cellMaxOverlapOverD = Sample::kNaN;
  Real minStepsMeasured = Sample::kNaN;
  Real energyResidual = Sample::kNaN;       // |Sample::energyResidual| at the end of the run
  Real energyResidualMax = Sample::kNaN;    // max |Sample::energyResidual| over the run
  Real meanQ = Sample::kNaN;                // time average of q [%]
  Real rmsQ = Sample::kNaN, rmsDxCm = Sample::kNaN, meanQDiff = Sample::kNaN;  // against the reference
  // Cost.
  int beads = 0;
  long steps = 0;
  double wallSeconds = 0;
  std::vector<double> burstRates;
  double particleStepsPerSecond = Sample::kNaN;  // median burst
  double costPerSimSecond = Sample::kNaN;        // beads / (dt * rate): wall s per simulated s
  // Derived by scoreResults.
  double score = Sample::kNaN;
  std::string limitedBy;
  bool onFront = false;
};

// The candidate's cache file (DIR/cells/<name>.json): one flat object of numbers (NaN written as null) and
// words; reading it back throws std::runtime_error on a missing key, nlohmann::json::exception on a wrong type.
nlohmann::ordered_json resultToJson(const TradeoffResult& r);
TradeoffResult resultFromJson(const nlohmann::json& j);

// Worst normalised error: max of |Δe|/tol, overlap/tol, |residual|/tol, and the three cell-run
// distances over the seed spread. Infinite for an aborted run or failed collision test. Fills score,
// limitedBy and onFront (Pareto front of cost against score).
void scoreResults(std::vector<TradeoffResult>& results, const SeedSpread& spread);
// The energy tolerance in use: kEnergyTolerance or twice the reference's residual, the larger.
double energyTolerance(const std::vector<TradeoffResult>& results);

struct StudyInfo {
  std::string command, commit, machine, started;
  double studyWallSeconds = 0;
  Real impactSpeed = 0, duration = 0;
  int beads = 0;
  std::string baseScene;        // where the base scene came from
  std::string initialState;     // how the shared initial state was made
  std::string spreadSetting;    // which setting gave the seed spread
  SeedSpread spread;
  std::vector<Real> seedMeanQ;
};

std::string resultsCsv(const std::vector<TradeoffResult>& results);
// The table and the recommendation; reference first.
std::string resultsMarkdown(const std::vector<TradeoffResult>& results, const StudyInfo& info);
// Cheapest resolved, completed candidate with score <= 1; -1 if none.
int recommendedIndex(const std::vector<TradeoffResult>& results);
// Error score against cost on log10 axes, Pareto front as a line (PlotBackend has no log axes).
// tradeoff.md's twin, tradeoff.json: the results table (app/report/json_table.h) and the provenance.
nlohmann::ordered_json resultsJson(const std::vector<TradeoffResult>& results, const StudyInfo& info);

void paretoPlot(const std::vector<TradeoffResult>& results, const std::string& path);

}  // namespace saw
