#include "app/studies/tradeoff_observables.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "app/report/json_table.h"
#include "app/scene/enum_names.h"
#include "app/scene/scene_reader.h"

namespace saw {
namespace {

std::vector<std::string> settingSets(const char* integrator, const char* dt, const char* cap) {
  return {std::string("solver.integrator=") + integrator, std::string("solver.dt=") + dt,
          std::string("solver.stiffness_cap=") + cap};
}

// The margins and their reasons are fixed here, before the study's first record was read; changing one
// is a change of the study, which the report names: the last commit that changed a line "kXxxMargin = "
// (git log -G, tradeoff_observables_command.cpp).
constexpr double kQMargin = 5;         // percentage points
constexpr double kT90Margin = 1;       // s
constexpr double kDxMargin = 2;        // mm
constexpr double kExitRateMargin = 2;  // beads/s
const char* const kQReason =
    "half of the narrowest region a claim gives q (the \"slightly larger\" claim's 0 to 10 points): a numerical "
    "error of half that region can move the verdict";
const char* const kT90Reason =
    "a fifth of the saturation claim's 5 s bound, and two widths of the 0.5 s running mean that t90 is read from";
const char* const kDxReason =
    "a third of a bead diameter (6 mm): a shift of the centres of mass smaller than a snapshot of the bed shows";

ObservableStatistic qStatistic(const std::string& name, const std::string& what) {
  return {name, "⟨q⟩_t, " + what, "points", ObservableField::q_mean, kQMargin, kQReason, {1, 2, 5, 10}};
}
ObservableStatistic t90Statistic(const std::string& name, const std::string& what) {
  return {name, "t90, " + what, "s", ObservableField::t90, kT90Margin, kT90Reason, {0.5, 1, 2, 5}};
}
ObservableStatistic dxStatistic(const std::string& name, const std::string& what) {
  return {name, "⟨Δx_cm⟩_t, " + what, "mm", ObservableField::dx_mean_mm, kDxMargin, kDxReason, {0.5, 1, 2, 5}};
}

ObservablesPlan makePlan() {
  ObservablesPlan p;
  p.settings = {
      {"fast", "verlet, dt 1e-5 s, E' cap 2e7 Pa (the sensitivity study's and phase map's)", settingSets("verlet", "1e-5 s", "2e7 Pa")},
      {"cap1.2e8", "verlet, dt 5e-6 s, E' cap 1.2e8 Pa", settingSets("verlet", "5e-6 s", "1.2e8 Pa")},
      {"production", "verlet, dt 2e-6 s, E' cap 1.2e9 Pa (the figure scenes')", settingSets("verlet", "2e-6 s", "1.2e9 Pa")},
      {"real", "verlet, dt 8e-7 s, real moduli (the reference)", settingSets("verlet", "8e-7 s", "none"), true},
      {"gear_production", "gear5, dt 2e-6 s, E' cap 1.2e9 Pa", settingSets("gear5", "2e-6 s", "1.2e9 Pa")},
      {"gear_real", "gear5, dt 8e-7 s, real moduli", settingSets("gear5", "8e-7 s", "none")},
  };
  p.scenes = {
      {"horizontal", "Figs. 2-4, horizontal drive (15 Hz, 0.5 cm, kappa = 0), 30 s, window from 15 s",
       {qStatistic("q_horizontal", "horizontal drive"), t90Statistic("t90_horizontal", "horizontal drive"),
        dxStatistic("dx_horizontal", "horizontal drive")}, {}, ""},
      {"vertical", "Figs. 2-4, vertical drive (15 Hz, 0.5 cm, kappa = 0), 40 s, window from 25 s",
       {qStatistic("q_vertical", "vertical drive"), t90Statistic("t90_vertical", "vertical drive"),
        dxStatistic("dx_vertical", "vertical drive")}, {}, ""},
      {"kappa", "Figs. 5-6 at kappa = 0.3 (10 Hz, 1 cm horizontal), 20 s, window from 10 s",
       {qStatistic("q_kappa", "kappa = 0.3"), dxStatistic("dx_kappa", "kappa = 0.3")}, {}, ""},
      {"continuous", "Fig. 8's continuous flow (gates open at 30 s, inlet on), 140 s, window from 60 s",
       {{"exit_rate", "exit rate, both gates", "beads/s", ObservableField::exit_rate, kExitRateMargin,
         "a tenth of the flow through the gates that Fig. 8's scene gives at the fast setting (23 beads/s, "
         "docs/CONTINUOUS.md)",
         {0.5, 1, 2, 5}},
        {"q_exit", "q of everything that left", "points", ObservableField::q_exit_final, kQMargin, kQReason, {1, 2, 5, 10}}},
       {"gear_production", "gear_real"},
       "Gear costs 2.6 times Verlet per step at the production setting (the cost table), which puts one Gear "
       "ensemble of the 140 s flow (3 seeds) at about 2.5 CPU-hours there and 6 at the real moduli; whether "
       "the integrator moves an observable is asked on the three batch scenes, whose bead-bead and "
       "bead-wall contacts are the flow's (the inlet and the gates add none)"},
  };
  return p;
}

}  // namespace

bool ObservableScene::runsAt(const std::string& setting) const {
  return std::find(settingsLeftOut.begin(), settingsLeftOut.end(), setting) == settingsLeftOut.end();
}

const NumericalSetting& ObservablesPlan::reference() const {
  for (const NumericalSetting& s : settings)
    if (s.reference) return s;
  throw std::logic_error("the trade-off plan has no reference setting");
}

const ObservablesPlan& observablesPlan() {
  static const ObservablesPlan plan = makePlan();
  return plan;
}

const StatisticResult* ObservablesResults::find(const std::string& statistic, const std::string& setting) const {
  for (const StatisticResult& r : statistics)
    if (r.statistic == statistic && r.setting == setting) return &r;
  return nullptr;
}

double ObservablesResults::costOf(const std::string& setting) const {
  for (const SettingCost& c : costs)
    if (c.setting == setting) return c.cpuPerSimSecondPerBead;
  return kNotANumber;
}

double statisticValue(const ObservableStatistic& s, const RunSummary& row) {
  switch (s.field) {
    case ObservableField::q_mean: return row.qMean;
    case ObservableField::t90: return row.t90;
    case ObservableField::dx_mean_mm: return 1000 * row.dxMean;
    case ObservableField::q_exit_final: return row.qExitFinal;
    case ObservableField::exit_rate: {
      // Both gates, both species: the bed-state means of the four exit-rate columns.
      double sum = 0;
      int found = 0;
      const std::vector<std::string>& columns = aggregatedBedColumns();
      for (std::size_t k = 0; k < columns.size() && k < row.bedMeans.size(); ++k)
        if (columns[k].rfind("exit_rate_", 0) == 0) {
          sum += row.bedMeans[k];
          ++found;
        }
      return found == 4 ? sum : kNotANumber;
    }
  }
  return kNotANumber;
}

Verdict withinMargin(const stats::Quantity& difference, double margin) { return stats::equivalence(difference, margin); }

ObservablesResults reduceObservables(const ObservablesPlan& plan, const std::vector<std::vector<SettingRuns>>& runs) {
  ObservablesResults out;
  std::vector<std::vector<double>> costSamples(plan.settings.size());
  std::size_t refIndex = 0;
  for (std::size_t k = 0; k < plan.settings.size(); ++k)
    if (plan.settings[k].reference) refIndex = k;
  for (std::size_t s = 0; s < plan.scenes.size() && s < runs.size(); ++s) {
    const ObservableScene& scene = plan.scenes[s];
    for (std::size_t k = 0; k < plan.settings.size() && k < runs[s].size(); ++k) {
      const SettingRuns& r = runs[s][k];
      out.runsPlanned += r.planned;
      out.runsDone += static_cast<int>(r.rows.size());
      out.stale += r.stale;
      // Costs from the scenes every setting runs, so that each setting's median is over the same mix of
      // scenes (the continuous flow costs more per bead than the closed cell, and not every setting runs it).
      const bool everySetting = scene.settingsLeftOut.empty();
      for (const RunSummary& row : r.rows) {
        out.runCommits.push_back(row.commit);
        if (everySetting && std::isfinite(row.cpuSeconds) && r.beads > 0 && r.simulatedSecondsPerRun > 0)
          costSamples[k].push_back(row.cpuSeconds / (r.beads * r.simulatedSecondsPerRun));
      }
    }
    for (const ObservableStatistic& stat : scene.statistics) {
      const auto valuesOf = [&](std::size_t k) {
        std::vector<double> v;
        if (k < runs[s].size())
          for (const RunSummary& row : runs[s][k].rows) v.push_back(statisticValue(stat, row));
        return v;
      };
      const stats::Quantity ref = stats::meanOf(valuesOf(refIndex), stat.unit);
      for (std::size_t k = 0; k < plan.settings.size(); ++k) {
        StatisticResult res;
        res.statistic = stat.name;
        res.setting = plan.settings[k].name;
        res.perSeed = valuesOf(k);
        res.value = stats::meanOf(res.perSeed, stat.unit);
        if (k == refIndex) {
          // The reference against itself: no difference by definition, so it meets every tolerance once
          // measured.
          res.difference = res.value.measured() ? stats::Quantity{0, 0, res.value.n, stat.unit, res.value.dof}
                                                : stats::Quantity{};
          res.interval = {0, 0, stats::kEquivalenceLevel};
          res.verdict = res.value.measured() ? Verdict::agrees : Verdict::not_measured;
        } else {
          res.difference = stats::difference(res.value, ref);
          res.interval = stats::confidenceInterval(res.difference, stats::kEquivalenceLevel);
          res.verdict = withinMargin(res.difference, stat.margin);
        }
        out.statistics.push_back(std::move(res));
      }
    }
  }
  for (std::size_t k = 0; k < plan.settings.size(); ++k)
    out.costs.push_back({plan.settings[k].name, costSamples[k].empty() ? kNotANumber : stats::median(costSamples[k]),
                         static_cast<int>(costSamples[k].size())});
  return out;
}

std::string cheapestWithin(const ObservablesPlan& plan, const ObservablesResults& r, const std::string& statistic,
                           double tolerance) {
  std::string best;
  double bestCost = kNotANumber;
  for (const NumericalSetting& s : plan.settings) {
    const StatisticResult* res = r.find(statistic, s.name);
    const double cost = r.costOf(s.name);
    if (!res || !std::isfinite(cost)) continue;
    const bool meets = s.reference ? res->verdict == Verdict::agrees
                                   : withinMargin(res->difference, tolerance) == Verdict::agrees;
    if (meets && (best.empty() || cost < bestCost)) {
      best = s.name;
      bestCost = cost;
    }
  }
  return best;
}

ObservablesResults resultsFromEvidence(const nlohmann::json& evidence) {
  ObservablesResults r;
  try {
    if (evidence.at("format").get<std::string>() != "sawtooth-tradeoff-evidence-1")
      throw std::runtime_error("format '" + evidence.at("format").get<std::string>() +
                               "', expected 'sawtooth-tradeoff-evidence-1'");
    for (const nlohmann::json& s : evidence.at("settings")) {
      const nlohmann::json& c = s.at("cpu_per_sim_s_per_bead");
      r.costs.push_back({s.at("name").get<std::string>(), c.is_number() ? c.get<double>() : kNotANumber, 0});
    }
    for (const nlohmann::json& st : evidence.at("statistics"))
      for (const nlohmann::json& res : st.at("results")) {
        StatisticResult x;
        x.statistic = st.at("name").get<std::string>();
        x.setting = res.at("setting").get<std::string>();
        x.value = quantityFromJson(res.at("value"));
        x.difference = quantityFromJson(res.at("difference"));
        x.interval = stats::confidenceInterval(x.difference, stats::kEquivalenceLevel);
        const std::optional<Verdict> v = parse<Verdict>(res.at("verdict").get<std::string>());
        if (!v) throw std::runtime_error("verdict '" + res.at("verdict").get<std::string>() + "' is not a verdict word");
        x.verdict = *v;
        r.statistics.push_back(std::move(x));
      }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a trade-off evidence file: ") + e.what());
  }
  return r;
}

std::string nearestObservableScene(const Scene& scene) {
  const auto opens = [&](const Gate& g) { return g.enabled && g.openTime < scene.solver.duration; };
  const bool gateOpens = opens(scene.container.left) || opens(scene.container.right);
  if (scene.inlet.enabled || gateOpens) return "continuous";
  if (scene.container.asymmetry > 0) return "kappa";
  return scene.drive.direction == DriveDirection::Vertical ? "vertical" : "horizontal";
}

std::string settingOfScene(const std::string& scenePath, const std::vector<std::string>& sets, const Scene& scene) {
  for (const NumericalSetting& s : observablesPlan().settings) {
    std::vector<std::string> with = sets;
    with.insert(with.end(), s.sets.begin(), s.sets.end());
    const Scene at = readScene(scenePath, with);
    if (at.solver.integrator == scene.solver.integrator && at.solver.dt == scene.solver.dt &&
        at.solver.stiffnessCap == scene.solver.stiffnessCap)
      return s.name;
  }
  return "";
}

const ObservableStatistic* statisticFor(const ObservablesPlan& plan, const std::string& sceneName,
                                        const std::string& shortName) {
  for (const ObservableScene& s : plan.scenes) {
    if (s.name != sceneName) continue;
    for (const ObservableStatistic& st : s.statistics)
      if (st.name == shortName || st.name == shortName + "_" + sceneName) return &st;
  }
  return nullptr;
}

}  // namespace saw
