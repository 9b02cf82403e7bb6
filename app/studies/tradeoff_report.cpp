#include "app/studies/tradeoff_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "app/report/json_table.h"
#include "app/report/number_format.h"
#include "app/report/report_provenance.h"
#include "app/report/table.h"
#include "app/scene/enum_names.h"
#include "render/plot_backend.h"

namespace saw {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A number as the report writes it: the report layer's formatter; not measured "–", infinite "inf".
std::string fmt(double v, NumberFormat f) {
  if (!std::isfinite(v)) return std::isnan(v) ? "–" : (v > 0 ? "inf" : "-inf");
  return formatNumber(v, f);
}
constexpr NumberFormat g2 = significantDigits(2), g3 = significantDigits(3);

std::string capText(Real cap) { return cap > 0 ? fmt(cap, g2) : "real"; }

// A cached result's enum word; `what` names the field in the message.
template <class E>
E enumFrom(const std::string& w, const char* what) {
  if (const std::optional<E> e = parse<E>(w)) return *e;
  throw std::runtime_error("unknown " + std::string(what) + " '" + w + "'");
}

// A cached number: null (a NaN written) or an absent key reads as fallback.
double num(const nlohmann::json& j, const std::string& key, double fallback) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? fallback : it->get<double>();
}

double need(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error("missing key \"" + key + "\"");
  return num(j, key, Sample::kNaN);
}

std::string str(const nlohmann::json& j, const std::string& key) { return j.value(key, std::string()); }

std::string status(const TradeoffResult& r) {
  std::vector<std::string> parts;
  if (r.unresolved) parts.push_back("unresolved");
  if (r.aborted) parts.push_back("aborted at t = " + fmt(r.endTime, g3) + " s");
  else if (r.dropAborted) parts.push_back("collision test aborted");
  std::string s;
  for (const std::string& p : parts) s.append(s.empty() ? "" : ", ").append(p);
  return s.empty() ? "ok" : s;
}

std::string nText(const TradeoffResult& r) { return fmt(r.stepsApriori, g3); }

}  // namespace

nlohmann::ordered_json resultToJson(const TradeoffResult& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  // Every number as a double, as the cache files have always been written.
  const auto set = [&j](const std::string& key, double v) { j[key] = jsonNumberOrNull(v); };
  const TradeoffCandidate& c = r.candidate;
  j["name"] = r.name;
  set("reference", c.reference ? 1.0 : 0.0);
  j["integrator"] = nameOf(c.integrator);
  set("steps_per_collision_nominal", c.fixedDt > 0 ? Sample::kNaN : c.stepsPerCollision);
  set("fixed_dt", c.fixedDt);
  set("stiffness_cap", c.stiffnessCap);
  j["dimension"] = nameOf(c.dimension);
  j["damping"] = nameOf(c.damping);
  set("dt", r.dt);
  set("steps_apriori", r.stepsApriori);
  set("unresolved", r.unresolved ? 1.0 : 0.0);
  set("n_pairs", static_cast<double>(r.pairLabels.size()));
  for (std::size_t k = 0; k < r.pairLabels.size(); ++k) {
    const std::string n = std::to_string(k);
    j["pair_" + n + "_label"] = r.pairLabels[k];
    set("pair_" + n + "_e", r.restitution[k]);
    set("pair_" + n + "_e_ref", r.restitutionRef[k]);
  }
  set("e_err_max", r.restitutionErrorMax);
  set("drop_max_overlap_over_d", r.dropMaxOverlapOverD);
  set("drop_aborted", r.dropAborted ? 1.0 : 0.0);
  set("aborted", r.aborted ? 1.0 : 0.0);
  j["abort_reason"] = r.abortReason;
  set("end_time", r.endTime);
  set("cell_max_overlap_over_d", r.cellMaxOverlapOverD);
  set("min_steps_measured", r.minStepsMeasured);
  set("energy_residual", r.energyResidual);
  set("energy_residual_max", r.energyResidualMax);
  set("mean_q", r.meanQ);
  set("rms_q", r.rmsQ);
  set("rms_dx_cm", r.rmsDxCm);
  set("mean_q_diff", r.meanQDiff);
  set("beads", r.beads);
  set("steps", static_cast<double>(r.steps));
  set("wall_s", r.wallSeconds);
  set("n_bursts", static_cast<double>(r.burstRates.size()));
  for (std::size_t k = 0; k < r.burstRates.size(); ++k) set("burst_" + std::to_string(k), r.burstRates[k]);
  set("particle_steps_per_s", r.particleStepsPerSecond);
  set("cost_s_per_sim_s", r.costPerSimSecond);
  return j;
}

TradeoffResult resultFromJson(const nlohmann::json& j) {
  TradeoffResult r;
  TradeoffCandidate& c = r.candidate;
  c.reference = need(j, "reference") != 0;
  c.integrator = enumFrom<Integrator>(str(j, "integrator"), "integrator");
  c.fixedDt = num(j, "fixed_dt", 0);
  c.stepsPerCollision = num(j, "steps_per_collision_nominal", 0);
  c.stiffnessCap = need(j, "stiffness_cap");
  c.dimension = enumFrom<Dimension>(str(j, "dimension"), "dimension");
  c.damping = enumFrom<DampingMode>(str(j, "damping"), "damping");
  r.name = str(j, "name");
  r.dt = need(j, "dt");
  r.stepsApriori = need(j, "steps_apriori");
  r.unresolved = need(j, "unresolved") != 0;
  const int pairs = static_cast<int>(need(j, "n_pairs"));
  for (int k = 0; k < pairs; ++k) {
    const std::string n = std::to_string(k);
    r.pairLabels.push_back(str(j, "pair_" + n + "_label"));
    r.restitution.push_back(num(j, "pair_" + n + "_e", Sample::kNaN));
    r.restitutionRef.push_back(num(j, "pair_" + n + "_e_ref", Sample::kNaN));
  }
  r.restitutionErrorMax = num(j, "e_err_max", Sample::kNaN);
  r.dropMaxOverlapOverD = num(j, "drop_max_overlap_over_d", Sample::kNaN);
  r.dropAborted = need(j, "drop_aborted") != 0;
  r.aborted = need(j, "aborted") != 0;
  r.abortReason = str(j, "abort_reason");
  r.endTime = num(j, "end_time", 0);
  r.cellMaxOverlapOverD = num(j, "cell_max_overlap_over_d", Sample::kNaN);
  r.minStepsMeasured = num(j, "min_steps_measured", Sample::kNaN);
  r.energyResidual = num(j, "energy_residual", Sample::kNaN);
  r.energyResidualMax = num(j, "energy_residual_max", Sample::kNaN);
  r.meanQ = num(j, "mean_q", Sample::kNaN);
  r.rmsQ = num(j, "rms_q", Sample::kNaN);
  r.rmsDxCm = num(j, "rms_dx_cm", Sample::kNaN);
  r.meanQDiff = num(j, "mean_q_diff", Sample::kNaN);
  r.beads = static_cast<int>(need(j, "beads"));
  r.steps = static_cast<long>(need(j, "steps"));
  r.wallSeconds = need(j, "wall_s");
  const int bursts = static_cast<int>(num(j, "n_bursts", 0));
  for (int k = 0; k < bursts; ++k) r.burstRates.push_back(num(j, "burst_" + std::to_string(k), Sample::kNaN));
  r.particleStepsPerSecond = num(j, "particle_steps_per_s", Sample::kNaN);
  r.costPerSimSecond = num(j, "cost_s_per_sim_s", Sample::kNaN);
  return r;
}

double energyTolerance(const std::vector<TradeoffResult>& results) {
  double tol = kEnergyTolerance;
  for (const TradeoffResult& r : results)
    if (r.candidate.reference && std::isfinite(r.energyResidual)) tol = std::max(tol, 2 * r.energyResidual);
  return tol;
}

void scoreResults(std::vector<TradeoffResult>& results, const SeedSpread& spread) {
  std::vector<double> cost, score;
  const double energyTol = energyTolerance(results);
  for (TradeoffResult& r : results) {
    struct Term {
      const char* what;
      double value;
    };
    // The reference defines zero for the distances; its own score measures only absolute errors.
    const Term terms[] = {
        {"restitution", r.restitutionErrorMax / kRestitutionTolerance},
        {"overlap", std::max(r.cellMaxOverlapOverD, r.dropMaxOverlapOverD) / kOverlapTolerance},
        {"energy", r.energyResidual / energyTol},
        {"q(t)", r.candidate.reference ? 0 : r.rmsQ / spread.rmsQ},
        {"dx_cm(t)", r.candidate.reference ? 0 : r.rmsDxCm / spread.rmsDxCm},
        {"<q>", r.candidate.reference ? 0 : std::abs(r.meanQDiff) / spread.meanQ},
    };
    r.score = 0;
    r.limitedBy.clear();
    for (const Term& t : terms) {
      const double v = std::isnan(t.value) ? kInf : t.value;
      if (r.limitedBy.empty() || v > r.score) {
        r.score = v;
        r.limitedBy = t.what;
      }
    }
    if (r.aborted || r.dropAborted) {
      r.score = kInf;
      r.limitedBy = r.aborted ? "aborted" : "collision aborted";
    }
    cost.push_back(r.costPerSimSecond);
    score.push_back(r.score);
  }
  for (TradeoffResult& r : results) r.onFront = false;
  for (std::size_t i : paretoFront(cost, score)) results[i].onFront = true;
}

int recommendedIndex(const std::vector<TradeoffResult>& results) {
  int best = -1;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const TradeoffResult& r = results[i];
    if (r.candidate.reference || r.unresolved || r.aborted || !(r.score <= 1)) continue;
    if (best < 0 || r.costPerSimSecond < results[best].costPerSimSecond) best = static_cast<int>(i);
  }
  return best;
}

std::string resultsCsv(const std::vector<TradeoffResult>& results) {
  std::vector<std::string> pairs;
  for (const TradeoffResult& r : results)
    if (r.pairLabels.size() > pairs.size()) pairs = r.pairLabels;
  std::string s =
      "name,reference,integrator,steps_per_collision_nominal,dt,steps_apriori,stiffness_cap,dimension,damping,"
      "unresolved,aborted,end_time";
  for (const std::string& p : pairs) s += ",e_" + p + ",e_ref_" + p;
  s += ",e_err_max,drop_max_overlap_over_d,cell_max_overlap_over_d,min_steps_measured,energy_residual,energy_residual_max,mean_q,"
       "rms_q,rms_dx_cm,mean_q_diff,beads,steps,wall_s,particle_steps_per_s,cost_s_per_sim_s,score,limited_by,"
       "on_front,abort_reason\n";
  auto num = [](double v) {
    if (!std::isfinite(v)) return std::string(std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
    return formatNumber(v, significantDigits(6));
  };
  for (const TradeoffResult& r : results) {
    const TradeoffCandidate& c = r.candidate;
    std::vector<std::string> cells = {r.name, c.reference ? "1" : "0", nameOf(c.integrator),
                                      num(c.fixedDt > 0 ? Sample::kNaN : c.stepsPerCollision), num(r.dt),
                                      num(r.stepsApriori), num(c.stiffnessCap), nameOf(c.dimension),
                                      nameOf(c.damping), r.unresolved ? "1" : "0", r.aborted ? "1" : "0",
                                      num(r.endTime)};
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const bool has = k < r.restitution.size();
      cells.push_back(num(has ? r.restitution[k] : Sample::kNaN));
      cells.push_back(num(has ? r.restitutionRef[k] : Sample::kNaN));
    }
    std::string reason = r.abortReason;
    std::replace(reason.begin(), reason.end(), '"', '\'');
    for (double v : {r.restitutionErrorMax, r.dropMaxOverlapOverD, r.cellMaxOverlapOverD, r.minStepsMeasured,
                     r.energyResidual, r.energyResidualMax, r.meanQ, r.rmsQ, r.rmsDxCm, r.meanQDiff})
      cells.push_back(num(v));
    cells.push_back(std::to_string(r.beads));
    cells.push_back(std::to_string(r.steps));
    for (double v : {r.wallSeconds, r.particleStepsPerSecond, r.costPerSimSecond, r.score}) cells.push_back(num(v));
    cells.push_back(r.limitedBy);
    cells.push_back(r.onFront ? "1" : "0");
    cells.push_back("\"" + reason + "\"");
    for (std::size_t k = 0; k < cells.size(); ++k) s.append(k ? "," : "").append(cells[k]);
    s += '\n';
  }
  return s;
}

namespace {

// The reference first, then the candidates by increasing cost (a non-finite cost last).
std::vector<std::size_t> reportOrder(const std::vector<TradeoffResult>& results) {
  std::vector<std::size_t> order(results.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (results[a].candidate.reference != results[b].candidate.reference) return results[a].candidate.reference;
    const double ca = results[a].costPerSimSecond, cb = results[b].costPerSimSecond;
    return (std::isfinite(ca) ? ca : kInf) < (std::isfinite(cb) ? cb : kInf);
  });
  return order;
}

void appendSetup(std::string& s, const std::vector<TradeoffResult>& results, const StudyInfo& info) {
  s += "## Setup\n\n";
  s += "- Base scene: " + info.baseScene + "; " + std::to_string(info.beads) + " beads, cell runs of " +
       fmt(info.duration, g3) + " s of shaking.\n";
  s += "- dt of each candidate = (shortest elastic Hertz contact time over all contact types, with the cap, at "
       "the expected impact speed " + fmt(info.impactSpeed, g3) +
       " m/s) / N (docs/MODEL.md §2.4, §2.6). N < 5 is *unresolved*: `sawtooth run` refuses it unless "
       "`solver.allow_unresolved`; the study runs it anyway and records what the runtime monitor did.\n";
  s += "- Reference: gear5, N = 100, real moduli, slab model, paper_calibrated damping.\n";
  s += "- Initial state: " + info.initialState + "\n";
  s += "- Restitution: head-on collisions (every bead pair, and each species on the flat end wall) at the "
       "expected impact speed, gravity and drive off, velocities read 50 steps after the contact ends; "
       "|Δe| is against the reference numerics with the *same* damping mode (numerical error only; the "
       "damping modes agree at v_ref = 0.5 m/s and differ at other speeds by design).\n";
  s += "- Seed spread (" + info.spreadSetting + ", " + std::to_string(info.spread.seeds) +
       " seeds, mean over pairs): RMS Δq = " + fmt(info.spread.rmsQ, g3) + " pp, RMS Δx_cm = " +
       fmt(1e3 * info.spread.rmsDxCm, g3) + " mm, RMS Δ⟨q⟩ = " + fmt(info.spread.meanQ, g3) + " pp";
  if (!info.seedMeanQ.empty()) {
    s += " (⟨q⟩ per seed:";
    for (Real q : info.seedMeanQ) s += " " + fmt(q, g3);
    s += " %)";
  }
  s += ".\n";
  s += "- Error score = the worst of |Δe|/" + fmt(kRestitutionTolerance, g2) + ", (max overlap/d)/" +
       fmt(kOverlapTolerance, g2) + ", |energy residual at the end|/" +
       fmt(energyTolerance(results), g2) + " (" + fmt(kEnergyTolerance, g2) +
       " or twice the reference's own residual, whichever is larger)" +
       ", and the three cell-run distances over their seed spread. Score ≤ 1: no error a user can see. "
       "Aborted runs score ∞.\n";
  s += "- Cost = beads / (dt × particle-steps per CPU second): CPU seconds per simulated second on one core; the "
       "rate is the median of three timing bursts on the driven bed, timed in process CPU time, so that other work "
       "on the machine enters only through the caches and memory bandwidth it shares.\n\n";
}

// The recommended setting, the cheapest acceptable one at the real moduli, the unresolved count and the
// Pareto front.
void appendRecommendation(std::string& s, const std::vector<TradeoffResult>& results,
                          const std::vector<std::size_t>& order) {
  const TradeoffResult* ref = nullptr;
  for (const TradeoffResult& r : results)
    if (r.candidate.reference) ref = &r;
  s += "## Recommendation\n\n";
  const int rec = recommendedIndex(results);
  if (rec >= 0) {
    const TradeoffResult& r = results[rec];
    s += "Cheapest resolved setting with every error below its tolerance or the seed spread: **" + r.name + "** (" +
         nameOf(r.candidate.integrator) + ", dt = " + fmt(r.dt, g3) + " s, " + nText(r) +
         " steps per shortest collision, E'_cap = " + capText(r.candidate.stiffnessCap) + ", " +
         nameOf(r.candidate.dimension) + ", " + nameOf(r.candidate.damping) + "). Score " +
         fmt(r.score, fixedDigits(2)) + " (limited by " + r.limitedBy + "), max overlap " +
         fmt(100 * r.cellMaxOverlapOverD, g2) + " % of d in the cell and " +
         fmt(100 * r.dropMaxOverlapOverD, g2) + " % in the head-on impacts, |Δe| ≤ " + fmt(r.restitutionErrorMax, g2) +
         "; cost " + fmt(r.costPerSimSecond, g3) + " s per simulated second for " + std::to_string(r.beads) +
         " beads (" + fmt(r.particleStepsPerSecond / 1e6, g3) + " M particle-steps/s)";
    if (ref && std::isfinite(ref->costPerSimSecond))
      s += ", " + fmt(ref->costPerSimSecond / r.costPerSimSecond, g3) + "× cheaper than the reference";
    s += ".\n\n";
  } else {
    s += "No resolved candidate kept every error below its tolerance.\n\n";
  }
  int realBest = -1;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const TradeoffResult& r = results[i];
    if (r.candidate.reference || r.unresolved || r.aborted || r.candidate.stiffnessCap > 0 || !(r.score <= 1)) continue;
    if (realBest < 0 || r.costPerSimSecond < results[realBest].costPerSimSecond) realBest = static_cast<int>(i);
  }
  if (realBest >= 0 && realBest != rec)
    s += "With the real moduli the cheapest acceptable setting is **" + results[realBest].name + "** (dt = " +
         fmt(results[realBest].dt, g3) + " s, cost " + fmt(results[realBest].costPerSimSecond, g3) +
         " s per simulated second).\n\n";
  int aborted = 0, unresolved = 0;
  for (const TradeoffResult& r : results) {
    unresolved += r.unresolved;
    aborted += r.unresolved && r.aborted;
  }
  s += "Unresolved candidates (N < 5): " + std::to_string(unresolved) + ", of which the runtime monitor stopped " +
       std::to_string(aborted) + " before the end.\n\nPareto front (cost, score):";
  for (std::size_t i : order)
    if (results[i].onFront)
      s += " " + results[i].name + " (" + fmt(results[i].costPerSimSecond, g3) + " s, " +
           fmt(results[i].score, g2) + ");";
  s += "\n\n";
}

Table resultsTable(const std::vector<TradeoffResult>& results, const std::vector<std::size_t>& order) {
  Table t;
  t.columns = {{"candidate", "candidate", {}}, {"n", "N", {}}, {"dt", "dt [s]", {}}, {"cap", "E'_cap [Pa]", {}},
               {"model", "model", {}}, {"damping", "damping", {}}, {"e_err_max", "max |Δe|", {}},
               {"overlap_over_d", "max δ/d", {}}, {"energy_residual", "energy resid.", {}}, {"rms_q", "RMS Δq [pp]", {}},
               {"mean_q_diff", "Δ⟨q⟩ [pp]", {}}, {"rms_dx_cm", "RMS Δx_cm [mm]", {}}, {"rate", "M p-steps/s", {}},
               {"cost", "cost [s/sim s]", {}}, {"score", "score", {}}, {"limited_by", "limited by", {}},
               {"front", "front", {}}, {"status", "status", {}}};
  for (std::size_t i : order) {
    const TradeoffResult& r = results[i];
    const TradeoffCandidate& c = r.candidate;
    // An aborted run's cell-run distances cover only its first moments: not shown.
    auto cell = [&](double v, NumberFormat f) { return textCell(r.aborted ? std::string("–") : fmt(v, f)); };
    t.addRow({textCell(r.name), textCell(nText(r)), textCell(fmt(r.dt, g3)), textCell(capText(c.stiffnessCap)),
              textCell(nameOf(c.dimension)), textCell(nameOf(c.damping)), textCell(fmt(r.restitutionErrorMax, g2)),
              textCell(fmt(std::max(r.cellMaxOverlapOverD, r.dropMaxOverlapOverD), g2)), cell(r.energyResidual, g2),
              cell(r.rmsQ, g3), cell(r.meanQDiff, withSign(g3)), cell(1e3 * r.rmsDxCm, g3),
              textCell(fmt(r.particleStepsPerSecond / 1e6, g3)), textCell(fmt(r.costPerSimSecond, g3)),
              textCell(fmt(r.score, g2)), textCell(r.limitedBy), textCell(r.onFront ? "yes" : "", true), textCell(status(r))});
  }
  return t;
}

void appendResultsTable(std::string& s, const std::vector<TradeoffResult>& results,
                        const std::vector<std::size_t>& order) {
  s += "## Results\n\n";
  s += markdownTable(resultsTable(results, order));
  s += "\nN: a-priori steps per shortest collision at the expected impact speed. max δ/d: the larger of the "
       "cell run's and the collision tests' peak overlap over the diameter. Energy residual: "
       "|[E(t) − E(0)] − W + D| / (|W| + D) at the end of the cell run (the CSV also has the maximum over "
       "the run, which the first samples dominate, where |W| + D is still small). Files: tradeoff.csv (every column, per-pair e), "
       "tradeoff.json (this table and the study's provenance), pareto.png, cells/<name>.json (cache).\n";
}

}  // namespace

std::string resultsMarkdown(const std::vector<TradeoffResult>& results, const StudyInfo& info) {
  const std::vector<std::size_t> order = reportOrder(results);
  std::string s = "# Speed against accuracy: the trade-off study\n\n";
  s += "Measured on commit `" + info.commit + "`, " + info.machine + ", started " + info.started + "; the study took " +
       fmt(info.studyWallSeconds, fixedDigits(0)) + " s of wall time (the cells measured by this invocation; cells reused from the cache excluded).\n\n";
  s += "Regenerate: `" + info.command + "`\n\n";
  appendSetup(s, results, info);
  appendRecommendation(s, results, order);
  appendResultsTable(s, results, order);
  return s;
}

nlohmann::ordered_json resultsJson(const std::vector<TradeoffResult>& results, const StudyInfo& info) {
  nlohmann::ordered_json j;
  j["format"] = "sawtooth tradeoff report 1";
  // The one provenance block: every candidate was measured by this study's commit, on this machine.
  j["provenance"] = provenanceJson({{{info.commit, static_cast<int>(results.size())}}, info.commit, info.machine,
                                    info.started, "unknown"});
  j["wall_s"] = info.studyWallSeconds;
  j["command"] = info.command;
  j["beads"] = info.beads;
  j["results"] = jsonTable(resultsTable(results, reportOrder(results)));
  return j;
}

void paretoPlot(const std::vector<TradeoffResult>& results, const std::string& path) {
  // PlotBackend draws lines and markers on linear axes only, so the plot is of log10 values; a NaN
  // between points keeps a markers-only curve from being joined.
  constexpr double kFloor = 1e-3;  // scores below this sit on the floor of the plot
  auto lx = [](const TradeoffResult& r) { return std::log10(r.costPerSimSecond); };
  auto ly = [&](const TradeoffResult& r) { return std::log10(std::max(r.score, kFloor)); };
  PlotCurve gear, verlet, front, refc, tol;
  gear.label = "gear5";
  verlet.label = "verlet";
  front.label = "Pareto front";
  refc.label = "reference";
  tol.label = "score 1 (tolerance or seed spread)";
  gear.markers = verlet.markers = front.markers = refc.markers = true;
  double xlo = kInf, xhi = -kInf;
  std::vector<const TradeoffResult*> fr;
  for (const TradeoffResult& r : results) {
    if (!std::isfinite(r.costPerSimSecond) || r.costPerSimSecond <= 0 || !std::isfinite(r.score)) continue;
    PlotCurve& c = r.candidate.reference ? refc : r.candidate.integrator == Integrator::Gear5 ? gear : verlet;
    c.x.push_back(lx(r));
    c.y.push_back(ly(r));
    c.x.push_back(lx(r));
    c.y.push_back(Sample::kNaN);
    xlo = std::min(xlo, lx(r));
    xhi = std::max(xhi, lx(r));
    if (r.onFront) fr.push_back(&r);
  }
  std::sort(fr.begin(), fr.end(), [](auto* a, auto* b) { return a->costPerSimSecond < b->costPerSimSecond; });
  for (const TradeoffResult* r : fr) {
    front.x.push_back(lx(*r));
    front.y.push_back(ly(*r));
  }
  if (!(xlo <= xhi)) throw std::runtime_error("cannot plot " + path + ": no completed candidate");
  // The tolerance line also pads the x range (PlotBackend pads only y).
  const double pad = 0.05 * std::max(xhi - xlo, 0.5);
  tol.x = {xlo - pad, xhi + pad};
  tol.y = {0, 0};
  // An isolated point (NaN on both sides, no marker) is not drawn but widens the y range, so that the
  // legend (drawn in the lower right) sits below the data.
  double ylo = 0, yhi = 0;
  for (const PlotCurve* c : {&gear, &verlet, &refc})
    for (double y : c->y)
      if (std::isfinite(y)) {
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y);
      }
  tol.x.insert(tol.x.end(), {xhi, xhi, xhi});
  tol.y.insert(tol.y.end(), {Sample::kNaN, ylo - 1.2 * (yhi - ylo), Sample::kNaN});
  PlotSpec spec;
  spec.title = "Speed against accuracy (aborted runs not shown)";
  // Subscript digits, not PLplot's #d escape: a lowered line would fall below the page's bottom margin.
  spec.xLabel = "log₁₀ cost [CPU s per simulated s]";
  spec.yLabel = "log₁₀ error score";
  for (PlotCurve* c : {&gear, &verlet, &refc, &front, &tol})
    if (!c->x.empty()) spec.curves.push_back(*c);
  PlotBackend::draw(spec, path);
}

}  // namespace saw
