// The trade-off study's building blocks: the candidate grid (dt from steps per collision), the Pareto
// front, the head-on restitution helper against docs/MODEL.md §3 T1/T3, the curve distances, the cache
// round trip, and the --quick study end to end (files written, --resume reproduces them from cache).
#include <gtest/gtest.h>

#include <algorithm>

#include "render/png_io.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "app/scene/enum_names.h"
#include "app/run/provenance.h"
#include "app/studies/tradeoff_command.h"
#include "app/studies/tradeoff_grid.h"
#include "app/studies/tradeoff_measure.h"
#include "app/studies/tradeoff_report.h"
#include "app/cli/usage_error.h"
#include "sim/contact_params.h"

namespace saw {
namespace {

// The paper's materials with the impact speed fixed at 0.5 m/s, where §3 tabulates the contact times.
Scene sceneAtHalfMetrePerSecond() {
  Scene s = defaultTradeoffScene();
  s.solver.impactSpeed = 0.5;
  return s;
}

TEST(TradeoffGrid, DtFollowsFromStepsPerCollision) {
  const Scene base = sceneAtHalfMetrePerSecond();
  // Real moduli: the shortest contact is steel-steel, t_c = 2.0477e-5 s at 0.5 m/s (docs/MODEL.md §3 T3).
  TradeoffCandidate c;
  c.stepsPerCollision = 20;
  EXPECT_NEAR(shortestContactTime(candidateScene(base, c)), 2.0477e-5, 2e-3 * 2.0477e-5);
  EXPECT_NEAR(candidateDt(base, c), 2.0477e-5 / 20, 2e-3 * 2.0477e-5 / 20);
  EXPECT_NEAR(candidateStepsPerCollision(base, c), 20, 1e-9);
  // A cap lengthens the steel-steel contact as E'^(-2/5) until another pair is the shortest: dt can
  // only grow, and N stays what was asked for.
  for (Real cap : {6.6e9, 1.2e9, 1.2e8, 2e7}) {
    TradeoffCandidate s = c;
    s.stiffnessCap = cap;
    EXPECT_GT(candidateDt(base, s), candidateDt(base, c)) << cap;
    EXPECT_NEAR(candidateStepsPerCollision(base, s), 20, 1e-9) << cap;
  }
  // At 2e7 Pa every pair is capped, so t_c scales from the real plastic-plastic value as E'^(-2/5)
  // only if plastic-plastic stays the shortest; check the scaling on the steel-steel pair directly.
  Scene soft = base;
  soft.solver.stiffnessCap = 2e7;
  const ContactTable real = buildContactTable(base), capped = buildContactTable(soft);
  const ContactParams &a = real.of(0, 0), &b = capped.of(0, 0);
  EXPECT_NEAR(b.contactTime(0.5) / a.contactTime(0.5), std::pow(a.effModulus / 2e7, 0.4), 1e-9);
  // A fixed dt is kept, and N follows from it: the paper's dt is unresolved for real steel.
  TradeoffCandidate paper;
  paper.fixedDt = 1e-5;
  EXPECT_EQ(candidateDt(base, paper), 1e-5);
  EXPECT_NEAR(candidateStepsPerCollision(base, paper), 2.0477, 2e-3 * 2.0477);
  // The study allows unresolved runs so that it can record them.
  EXPECT_TRUE(candidateScene(base, paper).solver.allowUnresolved);
}

TEST(TradeoffGrid, FullAndQuickGrids) {
  const Scene base = defaultTradeoffScene();
  for (bool quick : {false, true}) {
    const std::vector<TradeoffCandidate> g = tradeoffGrid(quick);
    std::set<std::string> names, integrators, caps, dims, damping;
    int unresolved = 0;
    for (const TradeoffCandidate& c : g) {
      EXPECT_TRUE(names.insert(c.name()).second) << "duplicate " << c.name();
      EXPECT_FALSE(c.reference);
      integrators.insert(nameOf(c.integrator));
      caps.insert(std::to_string(c.stiffnessCap));
      dims.insert(nameOf(c.dimension));
      damping.insert(nameOf(c.damping));
      const Real n = candidateStepsPerCollision(base, c);
      if (c.fixedDt == 0) {
        EXPECT_NEAR(n, c.stepsPerCollision, 1e-9) << c.name();
      }
      unresolved += n < 5;
    }
    EXPECT_EQ(integrators.size(), 2u);
    EXPECT_EQ(dims.size(), 2u);
    EXPECT_EQ(damping.size(), 2u);
    EXPECT_GE(unresolved, 1);  // the paper's dt with the real moduli
    if (quick) {
      EXPECT_EQ(g.size(), 5u);
    } else {
      EXPECT_EQ(caps.size(), 5u);
      EXPECT_GT(g.size(), 40u);
    }
  }
  EXPECT_EQ(referenceCandidate().name(), "reference_gear5_n100_real_slab_cal");
  TradeoffCandidate c;
  c.integrator = Integrator::Verlet;
  c.fixedDt = 1e-5;
  c.stiffnessCap = 6.6e9;
  c.dimension = Dimension::Planar;
  c.damping = DampingMode::Tsuji;
  EXPECT_EQ(c.name(), "verlet_dt1e-5_cap6.6e9_planar_tsuji");
}

TEST(TradeoffPareto, HandMadePoints) {
  // cost:   1    2    3    4    5    2    6
  // error: 10    5    5    1    1    8  0.5   -> front: 0 (cheapest), 1, 3, 6
  const std::vector<double> cost = {1, 2, 3, 4, 5, 2, 6, NAN, 0.5};
  const std::vector<double> error = {10, 5, 5, 1, 1, 8, 0.5, 0.1, INFINITY};
  const std::vector<std::size_t> f = paretoFront(cost, error);
  EXPECT_EQ(f, (std::vector<std::size_t>{0, 1, 3, 6}));
  // Exact ties are both kept; one point alone is its own front; nothing finite, no front.
  EXPECT_EQ(paretoFront({1, 1}, {2, 2}), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(paretoFront({3}, {4}), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(paretoFront({NAN}, {1}).empty());
}

// docs/MODEL.md §3 T1(b): steel on the PMMA wall at 0.5 m/s with Tsuji damping gives e = 0.700 ± 3e-3 and
// a contact 1.043 x the elastic t_c = 9.474e-5 s; T3: steel-plastic head-on gives e = sqrt(0.7 * 0.87)
// (geometric mixing). dt = t_c,min / 50 as in T1.
TEST(TradeoffRestitution, ResolvedCollisionsMatchPhysicsT1) {
  const Scene base = sceneAtHalfMetrePerSecond();
  for (Integrator in : {Integrator::Gear5, Integrator::Verlet}) {
    TradeoffCandidate c;
    c.integrator = in;
    c.stepsPerCollision = 50;
    c.damping = DampingMode::Tsuji;
    const Scene s = candidateScene(base, c);
    const RestitutionResult wall = measureRestitution(s, 0, -1, 0.5);
    SCOPED_TRACE(nameOf(in));
    ASSERT_FALSE(wall.aborted) << wall.abortReason;
    EXPECT_EQ(wall.label, "steel-wall");
    EXPECT_NEAR(wall.restitution, 0.700, 3e-3);
    EXPECT_NEAR(wall.contactSteps * s.solver.dt, 1.043 * 9.474e-5, 0.01 * 1.043 * 9.474e-5 + 2 * s.solver.dt);
    // delta_max x 0.875 of the elastic 1.6094e-5 m (T1 b), over d = 6 mm.
    EXPECT_NEAR(wall.maxOverlapOverD, 0.875 * 1.6094e-5 / 6e-3, 0.01 * 0.875 * 1.6094e-5 / 6e-3);
    const RestitutionResult sp = measureRestitution(s, 0, 1, 0.5);
    ASSERT_FALSE(sp.aborted) << sp.abortReason;
    EXPECT_NEAR(sp.restitution, std::sqrt(0.70 * 0.87), 3e-3);
  }
  // paper_calibrated is exact at its calibration speed, 0.5 m/s (T1 b).
  TradeoffCandidate cal;
  cal.stepsPerCollision = 50;
  const std::vector<RestitutionResult> all = measureAllRestitution(candidateScene(base, cal), 0.5);
  ASSERT_EQ(all.size(), 5u);  // 3 pairs + 2 walls
  EXPECT_EQ(all[2].label, "plastic-plastic");
  EXPECT_NEAR(all[2].restitution, 0.870, 3e-3);
  EXPECT_NEAR(all[4].restitution, 0.870, 3e-3);
}

TEST(TradeoffRestitution, UnresolvedCollisionCreatesEnergy) {
  // The paper's dt with real steel (~2 steps per collision): e is wrong by O(1) (docs/MODEL.md §2.3);
  // the helper must report it rather than crash.
  TradeoffCandidate c;
  c.fixedDt = 1e-5;
  c.integrator = Integrator::Verlet;
  const RestitutionResult r = measureRestitution(candidateScene(sceneAtHalfMetrePerSecond(), c), 0, 0, 0.5);
  if (!r.aborted) {
    EXPECT_GT(std::abs(r.restitution - 0.70), 0.05);
  }
}

std::vector<Sample> series(std::vector<double> q, std::vector<double> dx) {
  std::vector<Sample> s(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    s[i].t = 0.01 * i;
    s[i].q = q[i];
    s[i].dxCm = dx[i];
  }
  return s;
}

TEST(TradeoffMeasure, CurveDistanceAndSpread) {
  const auto a = series({0, 2, 4, 6}, {0, 0, 0, 0});
  const auto b = series({0, 0, 0, 0}, {1e-3, 1e-3, 1e-3, 1e-3});
  const CurveDistance d = compareSeries(a, b);
  EXPECT_NEAR(d.rmsQ, std::sqrt((0 + 4 + 16 + 36) / 4.0), 1e-12);
  EXPECT_NEAR(d.rmsDxCm, 1e-3, 1e-15);
  EXPECT_NEAR(d.meanQDiff, 3, 1e-12);
  EXPECT_NEAR(timeAverageQ(a), 3, 1e-12);
  // The common prefix only; NaN samples are skipped.
  const auto c = series({0, NAN}, {0, 0});
  EXPECT_EQ(compareSeries(a, c).samples, 1);
  const SeedSpread s = seedSpread({a, b, b});
  EXPECT_EQ(s.seeds, 3);
  EXPECT_NEAR(s.rmsQ, 2 * d.rmsQ / 3, 1e-12);          // pairs ab, ab, bb
  EXPECT_NEAR(s.meanQ, std::sqrt(2 * 9 / 3.0), 1e-12);
  EXPECT_NEAR(median({3, 1, 2}), 2, 0);
  EXPECT_NEAR(median({4, 1, 2, 3}), 2.5, 0);
}

TEST(TradeoffCache, JsonAndStateRoundTrip) {
  TradeoffResult r;
  r.candidate.integrator = Integrator::Verlet;
  r.candidate.stiffnessCap = 1.2e8;
  r.candidate.dimension = Dimension::Planar;
  r.candidate.damping = DampingMode::Tsuji;
  r.name = r.candidate.name();
  r.dt = 1.234567890123e-6;
  r.pairLabels = {"steel-steel", "steel-wall"};
  r.restitution = {0.7, NAN};
  r.restitutionRef = {0.69, 0.7};
  r.aborted = true;
  r.abortReason = "overlap of 12 \"%\" at t = 0.1 s\n(§2.5)";
  r.burstRates = {1e6, 2e6, 3e6};
  const TradeoffResult back = resultFromJson(nlohmann::json::parse(resultToJson(r).dump()));
  EXPECT_EQ(back.name, r.name);
  EXPECT_EQ(back.candidate.name(), r.candidate.name());
  EXPECT_EQ(back.dt, r.dt);
  EXPECT_EQ(back.pairLabels, r.pairLabels);
  EXPECT_EQ(back.restitution[0], 0.7);
  EXPECT_TRUE(std::isnan(back.restitution[1]));
  EXPECT_TRUE(back.aborted);
  EXPECT_EQ(back.abortReason, r.abortReason);
  EXPECT_EQ(back.burstRates, r.burstRates);
  EXPECT_THROW(resultFromJson(nlohmann::json::parse("{\"a\": [1]}")), std::runtime_error);  // no "reference"
  std::vector<BeadState> beads(2);
  beads[1].species = 1;
  beads[1].position = Vec3(0.1, 1.0 / 3.0, 3.3e-3);
  beads[1].omega = Vec3(0, 0, -7.25);
  const Scene scene = paperDefaultScene();
  const std::vector<BeadState> again = parseBeadStatesCsv(beadStatesCsv(beads, scene), scene, "beads.csv");
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].species, 1);
  EXPECT_EQ(again[1].position, beads[1].position);
  EXPECT_EQ(again[1].omega, beads[1].omega);
}

// The whole --quick study (a smoke test of every stage; < 2 minutes on a loaded machine), then
// --resume, which must take every cell from the cache and write the same table.
TEST(TradeoffQuick, WritesReportAndResumes) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_tradeoff_quick_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(runTradeoffCommand({"--quick", "--out", dir.string()}), 0);
  for (const char* f : {"tradeoff.csv", "tradeoff.md", "tradeoff.json", "pareto.png"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string csv = readFileOrEmpty((dir / "tradeoff.csv").string());
  int rows = 0;
  for (char ch : csv) rows += ch == '\n';
  EXPECT_EQ(rows, 1 + 1 + 5);  // header, reference, five candidates
  EXPECT_NE(csv.find("reference_gear5_n100_real_slab_cal"), std::string::npos);
  EXPECT_NE(csv.find("verlet_dt1e-5_real_slab_cal"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "cells" / "verlet_dt1e-5_real_slab_cal.json"));
  // The twin holds the same rows as the report's table, by column key.
  const nlohmann::json twin = nlohmann::json::parse(readFileOrEmpty((dir / "tradeoff.json").string()));
  EXPECT_EQ(twin["format"], "sawtooth tradeoff report 1");
  ASSERT_EQ(twin["results"].size(), 6u) << twin.dump(2);
  int references = 0;
  for (const auto& row : twin["results"]) references += row["candidate"] == "reference_gear5_n100_real_slab_cal";
  EXPECT_EQ(references, 1) << twin.dump(2);
  // The resumed study also writes the compact plot for the docs: same text chunks, at most 1600 px wide.
  ASSERT_EQ(runTradeoffCommand({"--quick", "--out", dir.string(), "--resume", "--docs-figures", (dir / "docs").string()}), 0);
  EXPECT_EQ(readFileOrEmpty((dir / "tradeoff.csv").string()), csv);
  const PngFile full = readPng((dir / "pareto.png").string()), compact = readPng((dir / "docs" / "pareto.png").string());
  EXPECT_LE(compact.image.width, 1600);
  EXPECT_EQ(compact.image.width, std::min(full.image.width, 1600));
  EXPECT_EQ(compact.text, full.text);
  EXPECT_THROW(runTradeoffCommand({"--bogus"}), UsageError);  // main exits with 2
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saw
