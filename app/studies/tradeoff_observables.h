// The trade-off study on what users read (`sawtooth tradeoff observables`, docs/TRADEOFF.md): each numerical
// setting of the front users pick (the fast setting, a cap between, the production setting, the real moduli;
// Verlet, and the paper's Gear integrator at the production setting and at the real moduli) runs the
// observable scenes of scenes/tradeoff/ — Figs. 2-4's two drives to their plateaus, one asymmetric kappa,
// Fig. 8's continuous flow — as a seed ensemble through `sweep`, one records folder per scene and setting,
// so the study resumes in any checkout. Each observable's mean over seeds is compared with the real-moduli
// reference's: the difference with its 90 % interval (app/report/statistics.h) against a smallest
// difference that matters, stated with its reason before any result was read. The cost of a setting is
// the CPU time of its own runs. No I/O here beyond reading run folders and records.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report/statistics.h"
#include "app/studies/sweep_aggregate.h"
#include "sim/scene.h"

namespace saw {

// A numerical setting: the --set overrides its runs carry.
struct NumericalSetting {
  std::string name;          // records folder and table key: "fast"
  std::string label;         // for people: "verlet, dt 1e-5 s, E' cap 2e7 Pa"
  std::vector<std::string> sets;
  bool reference = false;    // the one every difference is taken against
};

// What a statistic reads from a run's summary.
enum class ObservableField { q_mean, t90, dx_mean_mm, exit_rate, q_exit_final };

// One number a user reads off a scene: ⟨q⟩_t, t90, ⟨Δx_cm⟩_t, an exit rate.
struct ObservableStatistic {
  std::string name;          // "q_horizontal"
  std::string label;         // "⟨q⟩_t, horizontal drive"
  std::string unit;          // of the value and of the margin
  ObservableField field = ObservableField::q_mean;
  double margin = 0;         // the smallest difference that matters, in unit
  std::string marginReason;  // why that number
  std::vector<double> ladder;  // the tolerances of the one-glance table, ascending
};

// A scene of scenes/tradeoff/ and the statistics read from its runs.
struct ObservableScene {
  std::string name;          // "horizontal": scenes/tradeoff/<name>.yaml, records under <records>/<name>/
  std::string description;
  std::vector<ObservableStatistic> statistics;
  std::vector<std::string> settingsLeftOut;  // settings the plan does not run on this scene
  std::string leftOutReason;                 // why, for the report
  bool runsAt(const std::string& setting) const;
};

struct ObservablesPlan {
  std::vector<NumericalSetting> settings;   // ascending cost
  std::vector<ObservableScene> scenes;
  const NumericalSetting& reference() const;
};

// The study's plan (fixed in code: its margins are stated before any result, docs/TRADEOFF.md).
const ObservablesPlan& observablesPlan();

// The completed runs of one scene at one setting, from its run folders where present, else its records.
struct SettingRuns {
  std::vector<RunSummary> rows;   // completed runs only
  int planned = 0;                // runs the plan holds
  int stale = 0;                  // records of another scene (not counted)
  double simulatedSecondsPerRun = 0;  // settling + drive, the time a run's CPU time buys [s]
  int beads = 0;                  // of the scene
};

// One statistic at one setting: the mean over seeds, the difference from the reference with its 90 %
// interval, and the verdict of that interval against ±margin (agrees: the setting is equivalent to the
// reference within the margin; disagrees: it differs by more; inconclusive: the seeds cannot tell).
struct StatisticResult {
  std::string statistic, setting;
  stats::Quantity value;          // mean over seeds
  stats::Quantity difference;     // setting - reference
  stats::Interval interval;       // 90 % interval of the difference
  Verdict verdict = Verdict::not_measured;
  std::vector<double> perSeed;
};

// A setting's cost: median over its runs of CPU seconds per simulated second per bead, on the scenes
// every setting runs (a scene that leaves settings out does not count), so every median has one mix.
struct SettingCost {
  std::string setting;
  double cpuPerSimSecondPerBead = kNotANumber;
  int runs = 0;
};

struct ObservablesResults {
  std::vector<StatisticResult> statistics;  // scene order, then statistic, then setting order
  std::vector<SettingCost> costs;           // setting order
  int runsPlanned = 0, runsDone = 0, stale = 0;
  std::vector<std::string> runCommits;      // one per completed run
  const StatisticResult* find(const std::string& statistic, const std::string& setting) const;
  double costOf(const std::string& setting) const;
};

// The value a statistic reads from one run; NaN where the run does not carry it.
double statisticValue(const ObservableStatistic& s, const RunSummary& row);

// The verdict of a difference's 90 % interval against ±margin (two one-sided tests).
Verdict withinMargin(const stats::Quantity& difference, double margin);

// Reduce the runs (runs[scene][setting], the plan's order) to the study's results.
ObservablesResults reduceObservables(const ObservablesPlan& plan, const std::vector<std::vector<SettingRuns>>& runs);

// The cheapest setting (lowest measured cost) whose difference for `statistic` agrees within `tolerance`;
// empty when none does. The reference itself qualifies for every tolerance.
std::string cheapestWithin(const ObservablesPlan& plan, const ObservablesResults& r, const std::string& statistic,
                           double tolerance);

// The results an evidence file (observablesEvidence, tradeoff_observables_report.h) holds: each statistic's
// differences and verdicts and each setting's cost, for cheapestWithin. Throws std::runtime_error naming
// what is wrong when the JSON is not such a file.
ObservablesResults resultsFromEvidence(const nlohmann::json& evidence);

// The plan's scene nearest to a user's scene, whose observables stand for it: "continuous" when an inlet
// runs or a gate opens within the run, else "kappa" for asymmetric teeth, else the drive's direction.
std::string nearestObservableScene(const Scene& scene);

// The plan's setting a scene runs at: the one whose overrides, applied to the scene file (with the
// user's own `sets` first), leave its integrator, dt and stiffness cap unchanged; empty for none.
std::string settingOfScene(const std::string& scenePath, const std::vector<std::string>& sets, const Scene& scene);

// The statistic a user names for a scene of the plan ("q", "t90", "dx", "exit_rate", "q_exit"), or
// nullptr when the plan measures no such number there.
const ObservableStatistic* statisticFor(const ObservablesPlan& plan, const std::string& sceneName,
                                        const std::string& shortName);

}  // namespace saw
