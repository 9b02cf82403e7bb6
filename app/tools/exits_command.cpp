#include "app/tools/exits_command.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <tuple>

#include <nlohmann/json.hpp>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/report/number_format.h"
#include "app/report/statistics.h"
#include "app/report/table.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/scene/claims_reader.h"
#include "app/scene/enum_names.h"
#include "app/studies/figures_claims.h"
#include "render/plot_backend.h"
#include "render/series_table.h"
#include "sim/observables.h"

namespace saw {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Exit {
  bool heavy = false, inlet = false;
  int gate = 0;  // 0 left, 1 right
  double exited = 0, residence = 0;
};

struct RunExits {
  std::string dir;
  std::vector<Exit> exits;
  double open = 0, end = 0;  // the first gate's opening and the run's end [s]
  double sampleInterval = 0.01, exitWindow = 2;  // output.sample_interval and output.exit_window [s]
  std::string heavy, light;                      // the species' names
};

double numberOr(const nlohmann::json& j, const char* key, double fallback) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

// A run folder's exits.csv, with its run.json for the species (the densest is heavy), the gates' opening
// and the run's end.
RunExits readRun(const std::string& dir) {
  RunExits r;
  r.dir = dir;
  const nlohmann::json run = readJsonFileOrNull(dir + "/run.json");
  if (!run.is_object() || !run.contains("scene")) throw UsageError(dir + "/run.json: missing or not a run record");
  const nlohmann::json& scene = run["scene"];
  std::string& heavy = r.heavy;
  double densest = -1, lightest = std::numeric_limits<double>::infinity();
  for (const nlohmann::json& s : scene.at("species")) {
    const double rho = s.at("density").get<double>();
    if (rho > densest) densest = rho, heavy = s["name"].get<std::string>();
    if (rho < lightest) lightest = rho, r.light = s["name"].get<std::string>();
  }
  r.open = std::numeric_limits<double>::infinity();
  for (const char* g : {"left", "right"}) {
    const nlohmann::json& gate = scene.at("gates").at(g);
    if (gate.at("open_time").is_number()) r.open = std::min(r.open, gate["open_time"].get<double>());
  }
  r.end = numberOr(run, "time_simulated_s", kNaN);
  if (scene.contains("output")) {
    r.sampleInterval = numberOr(scene["output"], "sample_interval", r.sampleInterval);
    r.exitWindow = numberOr(scene["output"], "exit_window", r.exitWindow);
  }
  if (!std::isfinite(r.open) || !std::isfinite(r.end))
    throw UsageError(dir + "/run.json: a run whose gates never open or that has no simulated time");
  const std::string path = dir + "/exits.csv";
  const SeriesTable t = readCsvTable(path);
  const int sp = t.column("species"), origin = t.column("origin"), gate = t.column("gate"), ex = t.column("exit_t"),
            res = t.column("residence_s");
  if (sp < 0 || origin < 0 || gate < 0 || ex < 0 || res < 0)
    throw UsageError(path + ": expected the columns of exits.csv (species, origin, exit_t, gate, residence_s)");
  for (std::size_t k = 0; k < t.rows(); ++k) {
    Exit e;
    e.heavy = t.text[sp][k] == heavy;
    e.inlet = t.text[origin][k] == "inlet";
    e.gate = t.text[gate][k] == "right" ? 1 : 0;
    e.exited = t.values[ex][k];
    e.residence = t.values[res][k];
    if (!std::isfinite(e.exited)) throw UsageError(path + ": row " + std::to_string(k + 2) + " has no exit time");
    r.exits.push_back(e);
  }
  return r;
}

// The counts of the exits in [t0, t1) per [gate][heavy/light], all beads or the inlet-born ones.
void countIn(const RunExits& r, double t0, double t1, bool inletOnly, int c[2][2]) {
  c[0][0] = c[0][1] = c[1][0] = c[1][1] = 0;
  for (const Exit& e : r.exits)
    if (e.exited >= t0 && e.exited < t1 && (!inletOnly || e.inlet)) ++c[e.gate][e.heavy ? 0 : 1];
}

// The species each gate collects: the one most of the gate's exits over every run are (0 heavy, 1 light).
std::array<int, 2> gateTargets(const std::vector<RunExits>& runs) {
  int all[2][2] = {{0, 0}, {0, 0}};
  for (const RunExits& r : runs)
    for (const Exit& e : r.exits) ++all[e.gate][e.heavy ? 0 : 1];
  return {all[0][0] >= all[0][1] ? 0 : 1, all[1][0] >= all[1][1] ? 0 : 1};
}

double purity(const int c[2][2], int gate, int target) {
  const int n = c[gate][0] + c[gate][1];
  return n > 0 ? 100.0 * c[gate][target] / n : kNaN;
}

double meanOfFinite(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  return n > 0 ? s / n : kNaN;
}

std::string gateName(int g) { return g == 0 ? "left" : "right"; }

// The series a run's continuous-separation claims read (figures_claims.h exitHalves), rebuilt from its
// exits on its sample grid from the gates' opening: the cumulative exits at each sample time, and q over
// the beads that left within the last output.exit_window (q_exit_window), all beads or the inlet-born.
ExitHalves halvesOf(const RunExits& r, double from, bool inletOnly) {
  std::vector<double> ts, exited, qWindow;
  const long first = static_cast<long>(std::ceil(r.open / r.sampleInterval - 1e-9));
  for (long k = first; k * r.sampleInterval <= r.end + 1e-9; ++k) {
    const double t = k * r.sampleInterval;
    int cumulative = 0, window[2][2] = {{0, 0}, {0, 0}};
    for (const Exit& e : r.exits) {
      if ((inletOnly && !e.inlet) || e.exited > t + 1e-9) continue;
      ++cumulative;
      if (e.exited > t - r.exitWindow + 1e-9) ++window[e.gate][e.heavy ? 0 : 1];
    }
    ts.push_back(t);
    exited.push_back(cumulative);
    qWindow.push_back(separationFactor(window));
  }
  return exitHalves(ts, exited, qWindow, from);
}

// What every part of the reduction reads: the runs, the window, the binning and the gates' targets.
struct ExitsContext {
  std::vector<RunExits> runs;
  double open = 0, end = 0, from = 0, bin = 5;
  std::array<int, 2> target{};
  std::string speciesWord[2];
  std::string title, out;
};

void plotAgainstTime(const ExitsContext& c) {
  const std::vector<RunExits>& runs = c.runs;
  const double open = c.open, end = c.end, bin = c.bin;
  const std::array<int, 2>& target = c.target;
  const std::string* speciesWord = c.speciesWord;
  const std::string& title = c.title;
  const std::string& out = c.out;
  // Against time: bins of `bin` seconds from the opening, each the mean over runs.
  std::vector<double> centres;
  for (double t0 = open; t0 + bin <= end + 1e-9; t0 += bin) centres.push_back(t0 + 0.5 * bin);
  PlotSpec rate, pure;
  rate.title = title + ": exit rate";
  pure.title = title + ": purity";
  rate.xLabel = pure.xLabel = "t [s]";
  rate.yLabel = "exit rate [beads/s]";
  pure.yLabel = "purity [%]";
  pure.yMin = 0, pure.yMax = 100;
  for (int inletOnly = 0; inletOnly < 2; ++inletOnly)
    for (int g = 0; g < 2; ++g) {
      PlotCurve cr, cp;
      const std::string who = inletOnly ? "inlet-born" : "all beads";
      cr.label = gateName(g) + " gate, " + who;
      cp.label = gateName(g) + " gate (" + speciesWord[target[g]] + "), " + who;
      cr.markers = cp.markers = true;
      for (double c : centres) {
        std::vector<double> rs, ps;
        for (const RunExits& r : runs) {
          int n[2][2];
          countIn(r, c - 0.5 * bin, c + 0.5 * bin, inletOnly == 1, n);
          rs.push_back((n[g][0] + n[g][1]) / bin);
          ps.push_back(purity(n, g, target[g]));
        }
        cr.x.push_back(c), cp.x.push_back(c);
        cr.y.push_back(meanOfFinite(rs));
        cp.y.push_back(meanOfFinite(ps));
      }
      rate.curves.push_back(std::move(cr));
      pure.curves.push_back(std::move(cp));
    }
  PlotBackend::draw(rate, out + "/exit_rate.png");
  PlotBackend::draw(pure, out + "/purity.png");

}

void plotResidenceTimes(const ExitsContext& c) {
  const std::vector<RunExits>& runs = c.runs;
  const double end = c.end, from = c.from, bin = c.bin;
  const std::string* speciesWord = c.speciesWord;
  const std::string& title = c.title;
  const std::string& out = c.out;
  // Residence times of the inlet-born beads that left in the window, per species: the fraction per bin.
  PlotSpec rtd;
  rtd.title = title + ": residence times of inlet-born beads";
  rtd.xLabel = "residence time [s]";
  rtd.yLabel = "fraction per " + formatNumber(bin, significantDigits(3)) + " s";
  double longest = 0;
  for (const RunExits& r : runs)
    for (const Exit& e : r.exits)
      if (e.inlet && e.exited >= from && e.exited < end + 1e-9) longest = std::max(longest, e.residence);
  for (int s = 0; s < 2; ++s) {
    PlotCurve c;
    c.label = speciesWord[s];
    c.markers = true;
    std::vector<double> counts(static_cast<std::size_t>(longest / bin) + 1, 0);
    double total = 0;
    for (const RunExits& r : runs)
      for (const Exit& e : r.exits)
        if (e.inlet && e.exited >= from && e.exited < end + 1e-9 && (e.heavy ? 0 : 1) == s) counts[static_cast<std::size_t>(e.residence / bin)] += 1, total += 1;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      c.x.push_back((k + 0.5) * bin);
      c.y.push_back(total > 0 ? counts[k] / total : kNaN);
    }
    rtd.curves.push_back(std::move(c));
  }
  PlotBackend::draw(rtd, out + "/residence.png");

}

// The window [from, end]: per run, then mean +- SE over runs.
Table windowTable(const ExitsContext& c) {
  const std::vector<RunExits>& runs = c.runs;
  const double end = c.end, from = c.from;
  const std::array<int, 2>& target = c.target;
  const std::string* speciesWord = c.speciesWord;
  struct Row {
    std::string key, what, unit;
    std::vector<double> perRun;
  };
  std::vector<Row> rows;
  const auto add = [&](std::string key, std::string what, std::string unit, auto valueOf) {
    Row r{std::move(key), std::move(what), std::move(unit), {}};
    for (const RunExits& run : runs) r.perRun.push_back(valueOf(run));
    rows.push_back(std::move(r));
  };
  for (int inletOnly = 0; inletOnly < 2; ++inletOnly) {
    const std::string who = inletOnly ? "inlet-born" : "all";
    for (int g = 0; g < 2; ++g) {
      add("rate_" + gateName(g) + (inletOnly ? "_inlet" : ""), gateName(g) + " gate's exit rate, " + who, "beads/s",
          [&](const RunExits& r) {
            int n[2][2];
            countIn(r, from, end + 1e-9, inletOnly == 1, n);
            return (n[g][0] + n[g][1]) / (end - from);
          });
      add("purity_" + gateName(g) + (inletOnly ? "_inlet" : ""),
          gateName(g) + " gate's purity (" + speciesWord[target[g]] + "), " + who, "%", [&](const RunExits& r) {
            int n[2][2];
            countIn(r, from, end + 1e-9, inletOnly == 1, n);
            return purity(n, g, target[g]);
          });
    }
    add(std::string("q_exit") + (inletOnly ? "_inlet" : ""), "q of the exit streams (eq. 4), " + who, "%",
        [&](const RunExits& r) {
          int n[2][2];
          countIn(r, from, end + 1e-9, inletOnly == 1, n);
          return separationFactor(HalfCounts{n[0][0], n[0][1], n[1][0], n[1][1]});
        });
  }
  add("inlet_share", "inlet-born share of the exits", "%", [&](const RunExits& r) {
    int all[2][2], inl[2][2];
    countIn(r, from, end + 1e-9, false, all);
    countIn(r, from, end + 1e-9, true, inl);
    const int na = all[0][0] + all[0][1] + all[1][0] + all[1][1];
    return na > 0 ? 100.0 * (inl[0][0] + inl[0][1] + inl[1][0] + inl[1][1]) / na : kNaN;
  });
  for (int s = 0; s < 2; ++s)
    add("residence_" + std::string(s == 0 ? "heavy" : "light"), "mean residence of inlet-born " + speciesWord[s] + " beads",
        "s", [&](const RunExits& r) {
          std::vector<double> v;
          for (const Exit& e : r.exits)
            if (e.inlet && e.exited >= from && e.exited < end + 1e-9 && (e.heavy ? 0 : 1) == s) v.push_back(e.residence);
          return stats::summarize(v).mean;
        });

  Table table;
  table.columns = {{"quantity", "quantity", {}}, {"unit", "unit", {}}, {"mean", "mean ± SE over runs", {}}, {"n", "runs", {}}};
  for (std::size_t k = 0; k < runs.size(); ++k)
    table.columns.push_back({"run" + std::to_string(k + 1), std::filesystem::path(runs[k].dir).filename().string(),
                             significantDigits(3)});
  for (const Row& r : rows) {
    const stats::Quantity q = stats::meanOf(r.perRun, r.unit);
    std::vector<TableCell> cells{textCell(r.what), textCell(r.unit), textCell(formatValueSe(q, significantDigits(3))),
                                 numberCell(q.n)};
    for (double v : r.perRun) cells.push_back(numberCell(v));
    table.addRow(std::move(cells));
  }
  return table;
}

std::string claimsSection(const ExitsContext& c, const std::string& claimsPath) {
  const std::vector<RunExits>& runs = c.runs;
  const double from = c.from;
  // The paper's claims on continuous separation (steady_state, final_value_immediately), judged by the
  // rules of the claims file on the same statistics the figures study computes from series.csv.
  std::string claimsText;
  if (std::filesystem::exists(claimsPath)) {
    const ClaimsFile claims = readClaimsFile(claimsPath);
    Table verdicts;
    verdicts.columns = {{"claim", "claim", {}}, {"beads", "exits of", {}}, {"statistic", "statistic (mean ± SE over runs)", {}},
                        {"interval", "interval (the rule's level)", {}}, {"rule", "rule", {}}, {"verdict", "verdict", {}}};
    for (int inletOnly = 0; inletOnly < 2; ++inletOnly) {
      std::vector<double> drift, dq;
      for (const RunExits& r : runs) {
        const ExitHalves h = halvesOf(r, from, inletOnly == 1);
        drift.push_back(h.valid && h.rate > 0 ? (h.r2 - h.r1) / h.rate : kNaN);
        dq.push_back(h.valid ? h.dq : kNaN);
      }
      for (const auto& [id, values, unit] :
           {std::tuple<std::string, std::vector<double>, std::string>{"steady_state", drift, "share of the rate"},
            {"final_value_immediately", dq, "percentage points"}}) {
        const PaperClaim* c = claims.find(id);
        if (!c || c->quantities.empty()) continue;
        const ClaimJudgement j = judgeClaim(*c, {{c->quantities[0], stats::meanOf(values, unit)}});
        verdicts.addRow({textCell(id), textCell(inletOnly ? "inlet-born beads" : "all beads"),
                         textCell(formatValueSe(j.statistic, significantDigits(3)) + " " + unit),
                         textCell(formatInterval(j.interval, significantDigits(3))), textCell(ruleText(*c)),
                         textCell(std::string(nameOf(j.verdict)), true)});
      }
    }
    claimsText = "\nThe paper's claims on these streams, by the rules of " + claimsPath +
                 " (the statistics of the figures study, from the exits on the runs' sample grid):\n\n" +
                 markdownTable(verdicts);
  } else {
    claimsText = "\nClaims not judged: no claims file " + claimsPath + " (--claims FILE).\n";
  }
  return claimsText;
}

}  // namespace

int runExitsCommand(const std::vector<std::string>& rawArgs) {
  CliArgs a;
  try {
    a = parseCliArgs(rawArgs, {"--out", "--from", "--bin", "--title", "--claims"}, {});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (a.positional.empty() || !a.options.count("--out")) throw UsageError("expected run folders and --out DIR");
  const auto seconds = [&](const char* o, double fallback) {
    if (!a.options.count(o)) return fallback;
    char* end = nullptr;
    const std::string text = a.value(o, "");
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0)
      throw UsageError(std::string(o) + " expects a time in seconds >= 0, found '" + text + "'");
    return v;
  };
  ExitsContext c;
  for (const std::string& d : a.positional) c.runs.push_back(readRun(d));
  c.open = c.runs[0].open, c.end = c.runs[0].end;
  for (const RunExits& r : c.runs) c.open = std::min(c.open, r.open), c.end = std::min(c.end, r.end);
  c.from = seconds("--from", c.open), c.bin = seconds("--bin", 5);
  if (!(c.bin > 0)) throw UsageError("--bin must be above 0 s");
  if (!(c.from < c.end))
    throw UsageError("--from must lie before the runs' end (" + formatNumber(c.end, significantDigits(4)) + " s)");
  c.out = a.value("--out", "");
  std::filesystem::create_directories(c.out);
  c.target = gateTargets(c.runs);
  c.speciesWord[0] = c.runs[0].heavy, c.speciesWord[1] = c.runs[0].light;
  c.title = a.value("--title", "Exit streams");
  plotAgainstTime(c);
  plotResidenceTimes(c);
  const Table table = windowTable(c);
  const std::vector<RunExits>& runs = c.runs;
  const double open = c.open, end = c.end, from = c.from;
  const std::string& out = c.out;

  const std::string md = "Exit streams over [" + formatNumber(from, significantDigits(4)) + " s, " +
                         formatNumber(end, significantDigits(4)) + " s] of " + std::to_string(runs.size()) + " run" +
                         (runs.size() == 1 ? "" : "s") + " (gates open from " +
                         formatNumber(open, significantDigits(4)) + " s); SE over runs.\n\n" + markdownTable(table);
  const std::string claimsText = claimsSection(c, a.value("--claims", "scenes/claims.yaml"));
  writeFileAtomic(out + "/exit_streams.md", md + claimsText);
  writeFileAtomic(out + "/exit_streams.csv", csvTable(table));
  std::fputs((md + claimsText).c_str(), stdout);
  std::printf("wrote %s/exit_rate.png, purity.png, residence.png (each with its .svg), exit_streams.md and .csv\n",
              out.c_str());
  return kExitOk;
}

}  // namespace saw
