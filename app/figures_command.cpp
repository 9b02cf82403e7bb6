#include "app/figures_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/cli_args.h"
#include "app/figures_compose.h"
#include "app/figures_plan.h"
#include "app/figures_report.h"
#include "app/json_file.h"
#include "app/output_files.h"
#include "app/provenance.h"
#include "app/sweep_runner.h"
#include "app/usage_error.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

const char* kUsage =
    "usage: sawtooth figures [--quick] [--only fig5[,fig8]] [--jobs N] [--out DIR] [--report FILE] [--scenes DIR]\n"
    "                        [--compose-only]\n"
    "  Runs (or reuses) the sweeps of scenes/fig*.yaml that the figures need and writes DIR/fig2.png ... fig8.png,\n"
    "  fig2b.mp4, fig2c.mp4, fig8.mp4 and the report (default DIR outputs/paper, quick: outputs/paper-quick;\n"
    "  report: REPRODUCTION.md for a full run of all figures, else DIR/REPRODUCTION.md).\n";

std::string defaultScenesDir() {
  if (fs::exists("scenes/paper_common.yaml")) return "scenes";
  return std::string(SAWTOOTH_SOURCE_DIR) + "/scenes";
}

}  // namespace

int runFiguresCommand(const std::vector<std::string>& rawArgs) {
  const auto t0 = std::chrono::steady_clock::now();
  CliArgs args;
  FiguresContext ctx;
  try {
    args = parseCliArgs(rawArgs, {"--only", "--jobs", "--out", "--report", "--scenes"},
                        {"--quick", "--compose-only"});
    if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
    ctx.quick = args.has("--quick");
    ctx.figures = args.options.count("--only") ? parseFigureList(args.value("--only", "")) : figureNames();
    const std::string j = args.value("--jobs", std::to_string(std::max(1u, std::thread::hardware_concurrency())));
    ctx.jobs = std::atoi(j.c_str());
    if (ctx.jobs < 1 || j.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("--jobs expects a positive integer, found '" + j + "'");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what(), kUsage);
  }
  ctx.outDir = args.value("--out", ctx.quick ? "outputs/paper-quick" : "outputs/paper");
  ctx.scenesDir = args.value("--scenes", defaultScenesDir());
  const bool allFigures = ctx.figures.size() == figureNames().size();
  const std::string reportPath =
      args.value("--report", (!ctx.quick && allFigures) ? std::string("REPRODUCTION.md") : ctx.outDir + "/REPRODUCTION.md");

  // Plan everything first: a bad scene fails here, before any run starts.
  planFigures(ctx);
  std::vector<ChildRun> all;
  for (auto& [stem, s] : ctx.sweeps) {
    if (!args.has("--compose-only")) writeFrozenScene(s.plan);
    all.insert(all.end(), s.plan.children.begin(), s.plan.children.end());
  }
  // Longest runs first, so that the two job slots finish together.
  std::stable_sort(all.begin(), all.end(), [](const ChildRun& a, const ChildRun& b) { return a.cost > b.cost; });
  std::string names;
  for (const std::string& f : ctx.figures) names += (names.empty() ? "" : ",") + f;
  std::fprintf(stderr, "figures %s%s: %zu runs from %zu scenes into %s, %d at once\n", names.c_str(),
               ctx.quick ? " (quick)" : "", all.size(), ctx.sweeps.size(), ctx.outDir.c_str(), ctx.jobs);

  // --compose-only: draw from the run folders as they are (e.g. after a run elsewhere), run nothing.
  RunnerResult r;
  if (!args.has("--compose-only")) r = runChildren(all, ctx.jobs, "/proc/self/exe", stderr, "figures");
  ctx.runWallSeconds = r.wallSeconds;
  ctx.failedRuns = r.failed;
  // The run phase that simulated something is recorded, so that a later --compose-only or all-reused
  // invocation still reports what the whole paper cost.
  const std::string phasePath = ctx.outDir + "/last_run_phase.json";
  if (r.completed > 0) {
    fs::create_directories(ctx.outDir);
    const nlohmann::ordered_json phase = {{"wall_s", std::round(r.wallSeconds * 10) / 10},
                                          {"jobs", ctx.jobs},
                                          {"completed", r.completed},
                                          {"reused", r.reused},
                                          {"failed", r.failed}};
    writeFileAtomic(phasePath, jsonFileText(phase));
  }
  if (const nlohmann::json j = readJsonFileOrNull(phasePath); !j.is_null()) {
    const auto count = [&](const char* key) {
      const double v = jsonNumber(j, {key});
      return std::isfinite(v) ? static_cast<long>(v) : 0L;
    };
    ctx.lastRunPhase = formatDuration(jsonNumber(j, {"wall_s"})) + " wall with " + std::to_string(count("jobs")) +
                       " jobs, " + std::to_string(count("completed")) + " runs simulated, " +
                       std::to_string(count("reused")) + " reused (" + phasePath + ")";
  }
  std::fprintf(stderr, "figures: runs %d completed, %d reused, %d failed in %s\n", r.completed, r.reused, r.failed,
               formatDuration(r.wallSeconds).c_str());
  if (r.interrupted) return 130;

  // Aggregate each sweep, compose, report.
  for (auto& [stem, s] : ctx.sweeps) {
    s.rows = writeAggregate(s.plan);
    for (const RunSummary& row : s.rows)
      if (std::isfinite(row.runtime)) ctx.totalRunSeconds += row.runtime;
  }
  fs::create_directories(ctx.outDir);
  const std::vector<FigureOutput> figs = composeFigures(ctx);
  int problems = 0;
  for (const FigureOutput& f : figs) {
    for (const std::string& file : f.files) std::fprintf(stderr, "  wrote %s/%s\n", ctx.outDir.c_str(), file.c_str());
    for (const std::string& p : f.problems) std::fprintf(stderr, "  %s: %s\n", f.figure.c_str(), p.c_str()), ++problems;
  }
  const std::vector<Claim> claims = evaluateClaims(ctx);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::error_code ec;
  const fs::path reportDir = fs::absolute(reportPath).parent_path();
  std::string prefix = fs::relative(fs::absolute(ctx.outDir), reportDir, ec).generic_string();
  if (ec || prefix.empty() || prefix == ".") prefix = "";
  else prefix += "/";
  writeFileAtomic(reportPath, reproductionReport(ctx, figs, claims, prefix, wall));
  std::fprintf(stderr, "figures: wrote %s (%zu claims) in %s total\n", reportPath.c_str(), claims.size(),
               formatDuration(wall).c_str());
  for (const Claim& c : claims) std::fprintf(stderr, "  %-13s %s\n", c.verdict.c_str(), c.claim.c_str());
  return (r.failed || problems) ? 3 : 0;
}

}  // namespace saw
