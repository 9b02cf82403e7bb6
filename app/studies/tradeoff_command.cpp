#include "app/run/provenance.h"
#include "app/report/number_format.h"
#include "app/report/report_provenance.h"
#include "app/studies/tradeoff_command.h"
#include "app/studies/tradeoff_observables_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/scene/enum_names.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/scene/scene_reader.h"
#include "app/studies/figures_plan.h"
#include "app/studies/tradeoff_report.h"
#include "app/cli/usage_error.h"
#include "render/io_error.h"
#include "render/png_io.h"
#include "render/series_table.h"
#include "sim/stability.h"

namespace saw {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

// Study size: modest enough that the full grid fits in ~30-40 minutes of one core.
struct StudyConfig {
  bool quick = false;
  int totalBeads = 0;            // 0: keep the scene's counts
  Real duration = 0.5;           // shaking time of each cell run [s]
  Real sampleInterval = 0.01;    // [s]
  Real settleTime = -1;          // < 0: the scene's
  int seeds = 3;                 // for the seed-to-seed spread
  double burstParticleSteps = 1.5e6;  // per timing burst
};

StudyConfig configFor(bool quick) {
  StudyConfig c;
  c.quick = quick;
  if (quick) {
    c.totalBeads = 40;
    c.duration = 0.03;
    c.sampleInterval = 0.003;
    c.settleTime = 0.05;
    c.seeds = 2;
    c.burstParticleSteps = 1e5;
  }
  return c;
}

// The spread of q(t) between seeds is estimated with a cheaper setting than the reference: the
// docs/MODEL.md §2.6 production setting (only steel-steel softened).
TradeoffCandidate spreadCandidate() {
  TradeoffCandidate c;
  c.integrator = Integrator::Gear5;
  c.stepsPerCollision = 20;
  c.stiffnessCap = 6.6e9;
  return c;
}

// Settling uses the real moduli (the stiffest of all candidates), so that no candidate starts with
// overlaps beyond its own equilibrium: Verlet at 20 steps per collision.
TradeoffCandidate settleCandidate(Dimension dim) {
  TradeoffCandidate c;
  c.integrator = Integrator::Verlet;
  c.stepsPerCollision = 20;
  c.dimension = dim;
  return c;
}

std::string machineDescription() {
  return cpuModel() + ", nproc " + std::to_string(std::thread::hardware_concurrency()) + ", one thread per run";
}

class Study {
 public:
  Study(Scene base, StudyConfig cfg, std::string dir, bool resume)
      : base_(std::move(base)), cfg_(cfg), dir_(std::move(dir)), cells_(dir_ + "/cells"), resume_(resume) {
    impactSpeed_ = expectedImpactSpeed(base_);
    char buf[160];
    // "cost=cpu": costs are timed in CPU seconds; cells timed in wall seconds are measured again.
    std::snprintf(buf, sizeof buf, "|duration=%.17g|interval=%.17g|quick=%d|seeds=%d|cost=cpu", cfg_.duration,
                  cfg_.sampleInterval, cfg_.quick ? 1 : 0, cfg_.seeds);
    studyKey_ = sceneHashHex(resolvedSceneJson(base_) + buf);
  }

  Real impactSpeed() const { return impactSpeed_; }
  const SeedSpread& spread() const { return spread_; }
  const std::vector<Real>& seedMeanQ() const { return seedMeanQ_; }

  // The shared initial state of one seed and model dimension, settled once (and cached).
  const std::vector<BeadState>& initial(Dimension dim, int seedOffset) {
    const std::string key = std::string(nameOf(dim)) + "_seed" + std::to_string(base_.solver.seed + seedOffset);
    if (auto it = initial_.find(key); it != initial_.end()) return it->second;
    const std::string path = cells_ + "/initial_" + key + "_" + studyKey_ + ".csv";
    if (resume_ && fs::exists(path)) {
      try {
        return initial_[key] = parseBeadStatesCsv(readFileOrEmpty(path), base_, path);
      } catch (const std::exception& e) {
        log("  cache %s unreadable (%s): settling again", path.c_str(), e.what());
      }
    }
    Scene s = candidateScene(base_, settleCandidate(dim));
    s.solver.seed = base_.solver.seed + seedOffset;
    const auto t0 = Clock::now();
    std::vector<BeadState> st = settleInitialState(s);
    log("  settled %s (%zu beads, dt = %.3g s) in %.1f s", key.c_str(), st.size(), s.solver.dt, since(t0));
    writeFileAtomic(path, beadStatesCsv(st, s));
    return initial_[key] = std::move(st);
  }

  // Reference numerics (gear5, 100 steps, real moduli) with the given damping mode.
  const std::vector<RestitutionResult>& referenceRestitution(DampingMode m) {
    if (auto it = refRest_.find(m); it != refRest_.end()) return it->second;
    TradeoffCandidate c = referenceCandidate();
    c.damping = m;
    return refRest_[m] = measureAllRestitution(candidateScene(base_, c), impactSpeed_);
  }

  // One candidate: from the cache with --resume, measured otherwise.
  TradeoffResult run(const TradeoffCandidate& c, int seedOffset = 0, const std::string& prefix = {}) {
    const std::string name = prefix + c.name();
    const std::string json = cells_ + "/" + name + ".json", series = cells_ + "/" + name + "_series.csv";
    if (resume_ && fs::exists(json) && fs::exists(series)) {
      try {
        const nlohmann::json j = nlohmann::json::parse(readFileOrEmpty(json));
        if (j.value("study_key", std::string()) == studyKey_) {
          TradeoffResult r = resultFromJson(j);
          series_[name] = samplesFromTable(readSeriesCsv(series));
          log("  %-40s cached", name.c_str());
          return r;
        }
        log("  %-40s cache is from another study setup: measuring again", name.c_str());
      } catch (const std::exception& e) {
        log("  %-40s cache unreadable (%s): measuring again", name.c_str(), e.what());
      }
    }
    const auto t0 = Clock::now();
    TradeoffResult r = measure(c, seedOffset, name);
    nlohmann::ordered_json j = resultToJson(r);
    j["study_key"] = studyKey_;
    j["measured"] = utcTimestampNow();
    writeFileAtomic(series, seriesCsvText(series_[name], kExactDigits));
    writeFileAtomic(json, j.dump(2) + "\n");
    log("  %-40s dt %.3g s, N %.3g%s: |de| %.2g, overlap %.2g, resid %.2g, rms dq %.3g, %.3g Mps/s, %.0f s",
        name.c_str(), r.dt, r.stepsApriori, r.aborted ? " ABORTED" : "", r.restitutionErrorMax,
        r.cellMaxOverlapOverD, r.energyResidual, r.rmsQ, r.particleStepsPerSecond / 1e6, since(t0));
    return r;
  }

  // The seed-to-seed spread of the spread setting over cfg.seeds initial states.
  void measureSpread() {
    std::vector<std::vector<Sample>> runs;
    seedMeanQ_.clear();
    for (int k = 0; k < cfg_.seeds; ++k) {
      const std::string prefix = "seed" + std::to_string(base_.solver.seed + k) + "_";
      const TradeoffResult r = run(spreadCandidate(), k, prefix);
      runs.push_back(series_[prefix + spreadCandidate().name()]);
      seedMeanQ_.push_back(r.meanQ);
    }
    spread_ = seedSpread(runs);
  }

  void setReference(const TradeoffResult& r) { refSeries_ = series_[r.name]; }

 private:
  TradeoffResult measure(const TradeoffCandidate& c, int seedOffset, const std::string& name) {
    TradeoffResult r;
    r.candidate = c;
    r.name = name;
    const Scene s = candidateScene(base_, c);
    r.dt = s.solver.dt;
    r.stepsApriori = shortestContactTime(s) / r.dt;
    r.unresolved = r.stepsApriori < kRefuseStepsPerCollision;
    // Head-on collisions against the reference numerics with the same damping mode.
    const std::vector<RestitutionResult> rest = measureAllRestitution(s, impactSpeed_);
    const std::vector<RestitutionResult>& ref = referenceRestitution(c.damping);
    r.restitutionErrorMax = 0;
    r.dropMaxOverlapOverD = 0;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      r.pairLabels.push_back(rest[k].label);
      r.restitution.push_back(rest[k].restitution);
      r.restitutionRef.push_back(ref[k].restitution);
      r.dropAborted = r.dropAborted || rest[k].aborted;
      const double err = std::abs(rest[k].restitution - ref[k].restitution);
      r.restitutionErrorMax = std::isnan(err) ? err : std::max(r.restitutionErrorMax, err);
      r.dropMaxOverlapOverD = std::max(r.dropMaxOverlapOverD, rest[k].maxOverlapOverD);
    }
    // The cell run from the shared initial state.
    const long burst = std::max(200L, std::lround(cfg_.burstParticleSteps / std::max<std::size_t>(1, initial(c.dimension, seedOffset).size())));
    const CellRunResult cell =
        runCell(s, initial(c.dimension, seedOffset), cfg_.duration, cfg_.sampleInterval, burst);
    series_[name] = cell.series;
    r.aborted = cell.aborted;
    r.abortReason = cell.abortReason;
    r.endTime = cell.endTime;
    r.cellMaxOverlapOverD = cell.maxOverlapOverD;
    r.minStepsMeasured = cell.minStepsPerCollision;
    r.energyResidual = std::abs(cell.finalEnergyResidual);
    r.energyResidualMax = cell.maxAbsEnergyResidual;
    r.meanQ = timeAverageQ(cell.series);
    if (c.reference) {
      r.rmsQ = r.rmsDxCm = r.meanQDiff = 0;
    } else if (!refSeries_.empty()) {
      const CurveDistance d = compareSeries(cell.series, refSeries_);
      r.rmsQ = d.rmsQ;
      r.rmsDxCm = d.rmsDxCm;
      r.meanQDiff = d.meanQDiff;
    }
    r.beads = cell.beads;
    r.steps = cell.steps;
    r.wallSeconds = cell.wallSeconds;
    r.burstRates = cell.burstRates;
    r.particleStepsPerSecond = cell.particleStepsPerSecond;
    r.costPerSimSecond = r.beads / (r.dt * r.particleStepsPerSecond);
    return r;
  }

  static double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  template <class... A>
  static void log(const char* f, A... a) {
    std::fprintf(stderr, f, a...);
    std::fprintf(stderr, "\n");
  }

  Scene base_;
  StudyConfig cfg_;
  std::string dir_, cells_;
  bool resume_;
  Real impactSpeed_ = 0;
  std::string studyKey_;
  std::map<std::string, std::vector<BeadState>> initial_;
  std::map<DampingMode, std::vector<RestitutionResult>> refRest_;
  std::map<std::string, std::vector<Sample>> series_;
  std::vector<Sample> refSeries_;
  SeedSpread spread_;
  std::vector<Real> seedMeanQ_;
};

}  // namespace

Scene defaultTradeoffScene() {
  Scene s = paperDefaultScene();
  s.name = "tradeoff";
  s.container.teeth = 6;
  s.container.height = 0.12;
  s.container.left.enabled = s.container.right.enabled = false;
  s.species[0].count = 100;
  s.species[1].count = 100;
  s.solver.settleTime = 0.2;  // the lattice is ~4 cm deep: fallen and damped after ~0.15 s
  return s;
}

namespace {

// The study's base scene: the scene file named on the command line, or defaultTradeoffScene(); with
// the text the report gives for it. Throws SceneError.
void readBaseScene(const CliArgs& args, Scene& base, std::string& baseText) {
  if (args.positional.empty()) {
    base = defaultTradeoffScene();
    baseText = "the paper's materials (paperDefaultScene) in a 6-tooth, 12 cm cell with plain end walls";
  } else {
    base = readScene(args.positional[0]);
    baseText = "`" + args.positional[0] + "`";
  }
}

// Every species scaled to totalBeads in all, keeping the mixture ratio (the last takes the rounding).
void scaleToBeadCount(Scene& base, int totalBeads) {
  int total = 0;
  for (const Species& sp : base.species) total += sp.count;
  int left = totalBeads;
  for (std::size_t k = 0; k < base.species.size(); ++k) {
    const int n = k + 1 == base.species.size() ? left
                                               : static_cast<int>(std::lround(Real(totalBeads) * base.species[k].count / std::max(total, 1)));
    base.species[k].count = n;
    left -= n;
  }
}

// What the report says about how the study was run, before any cell has run.
StudyInfo studyInfo(const CliArgs& args, bool quick, const std::string& dir, const StudyConfig& cfg, const Scene& base,
                    const std::string& baseText) {
  StudyInfo info;
  info.command = "sawtooth tradeoff";
  if (!args.positional.empty()) info.command += " " + args.positional[0];
  if (quick) info.command += " --quick";
  info.command += " --out " + dir;
  info.commit = sourceCommit();
  info.machine = machineDescription();
  info.started = utcTimestampNow();
  info.baseScene = baseText;
  info.duration = cfg.duration;
  info.spreadSetting = spreadCandidate().name();
  info.initialState =
      "one state per seed and model, made by filling the cell from the seed and settling it for " +
      formatNumber(base.solver.settleTime, significantDigits(3)) + " s with Verlet at 20 steps per collision and the real moduli (the stiffest setting, so no candidate "
      "starts beyond its own equilibrium overlap); every candidate starts from a copy of it "
      "(InitialFill::Empty + addBead). Planar candidates start from the planar state of the same seed "
      "(same lattice sites and species, settled in the planar model) and are compared with the slab "
      "reference, so their distances include the model change.";
  return info;
}

// The reference, the seed spread, then every grid candidate, publishing tradeoff.csv / .md (and the
// plot every few candidates) as it goes. Throws SimError or std::runtime_error.
void runStudy(const Scene& base, const StudyConfig& cfg, const std::string& dir, bool resume,
              const std::string& baseText, StudyInfo& info) {
  const auto t0 = Clock::now();
  Study study(base, cfg, dir, resume);
  info.impactSpeed = study.impactSpeed();
  std::fprintf(stderr, "sawtooth tradeoff: %s, %s; expected impact speed %.3g m/s; output %s\n",
               cfg.quick ? "quick" : "full", baseText.c_str(), study.impactSpeed(), dir.c_str());
  std::vector<TradeoffResult> results;
  std::fprintf(stderr, "reference:\n");
  results.push_back(study.run(referenceCandidate()));
  study.setReference(results.back());
  info.beads = results.back().beads;
  std::fprintf(stderr, "seed spread (%d seeds):\n", cfg.seeds);
  study.measureSpread();
  info.spread = study.spread();
  info.seedMeanQ = study.seedMeanQ();
  // Cheapest first, so that an interrupted study has covered most of the grid; the report is
  // rewritten after every candidate (the plot every few), so it is always current.
  std::vector<TradeoffCandidate> grid = tradeoffGrid(cfg.quick);
  std::vector<std::pair<Real, TradeoffCandidate>> byCost;
  for (const TradeoffCandidate& c : grid) byCost.emplace_back(candidateDt(base, c), c);
  std::stable_sort(byCost.begin(), byCost.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  auto publish = [&](bool plot) {
    scoreResults(results, info.spread);
    info.studyWallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    writeFileAtomic(dir + "/tradeoff.csv", resultsCsv(results));
    writeFileAtomic(dir + "/tradeoff.md", resultsMarkdown(results, info));
    writeFileAtomic(dir + "/tradeoff.json", jsonFileText(resultsJson(results, info)));
    if (!plot) return;
    try {
      paretoPlot(results, dir + "/pareto.png");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "warning: pareto.png not written: %s\n", e.what());
    }
  };
  std::fprintf(stderr, "candidates (%zu, cheapest first):\n", byCost.size());
  for (std::size_t k = 0; k < byCost.size(); ++k) {
    results.push_back(study.run(byCost[k].second));
    publish(k + 1 == byCost.size() || k % 8 == 7);
  }
}

}  // namespace

int runTradeoffCommand(const std::vector<std::string>& rawArgs) {
  if (!rawArgs.empty() && rawArgs[0] == "observables")
    return runTradeoffObservablesCommand(std::vector<std::string>(rawArgs.begin() + 1, rawArgs.end()));
  CliArgs args;
  try {
    args = parseCliArgs(rawArgs, {"--out", "--docs-figures"}, {"--quick", "--resume"});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (args.positional.size() > 1)
    throw UsageError("expected at most one scene file, found " + std::to_string(args.positional.size()) +
                     " arguments");
  const bool quick = args.has("--quick"), resume = args.has("--resume");
  const StudyConfig cfg = configFor(quick);
  Scene base;
  std::string baseText;
  readBaseScene(args, base, baseText);
  base.inlet.enabled = false;
  if (cfg.totalBeads > 0) scaleToBeadCount(base, cfg.totalBeads);
  if (cfg.settleTime >= 0) base.solver.settleTime = cfg.settleTime;
  const std::string dir = args.value("--out", quick ? "outputs/tradeoff_quick" : "outputs/tradeoff");
  std::error_code ec;
  fs::create_directories(dir + "/cells", ec);
  if (ec) throw IoError("cannot create " + dir + "/cells: " + ec.message());

  StudyInfo info = studyInfo(args, quick, dir, cfg, base, baseText);
  runStudy(base, cfg, dir, resume, baseText, info);
  std::fprintf(stderr, "sawtooth tradeoff: done in %.0f s; %s/tradeoff.md, tradeoff.json, tradeoff.csv, pareto.png\n",
               info.studyWallSeconds, dir.c_str());
  // The compact plot that docs/TRADEOFF.md links (outputs/ is not committed).
  if (const std::string docs = args.value("--docs-figures", ""); !docs.empty()) {
    fs::create_directories(docs, ec);
    if (ec) throw IoError("cannot create " + docs + ": " + ec.message());
    try {
      writeShrunkCopy(dir + "/pareto.png", docs + "/pareto.png", kDocsFigureWidth);
    } catch (const std::exception& e) {
      throw IoError(std::string("the compact copy of pareto.png was not written: ") + e.what());
    }
    std::fprintf(stderr, "sawtooth tradeoff: compact copy %s/pareto.png\n", docs.c_str());
  }
  return kExitOk;
}

}  // namespace saw
