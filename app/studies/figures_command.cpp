#include "app/studies/figures_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/scene/claims_reader.h"
#include "app/scene/enum_names.h"
#include "app/studies/figures_compose.h"
#include "app/studies/figures_plan.h"
#include "app/studies/figures_report.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/studies/sweep_runner.h"
#include "app/cli/usage_error.h"
#include "render/png_io.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

std::string defaultScenesDir() { return fs::path(sourceTreeFile("scenes/paper_common.yaml")).parent_path().string(); }

// The command line into args and ctx (quick, figures, jobs). Throws UsageError.
void parseFiguresArgs(const std::vector<std::string>& rawArgs, CliArgs& args, FiguresContext& ctx) {
  try {
    args = parseCliArgs(rawArgs, {"--only", "--jobs", "--out", "--report", "--scenes", "--docs-figures", "--set", "--claims"},
                        {"--quick", "--compose-only"});
    if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
    ctx.quick = args.has("--quick");
    ctx.sets = args.all("--set");
    ctx.figures = args.options.count("--only") ? parseFigureList(args.value("--only", "")) : figureNames();
    const std::string j = args.value("--jobs", std::to_string(std::max(1u, std::thread::hardware_concurrency())));
    ctx.jobs = static_cast<int>(integerOption("--jobs", j, 1, 4096));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// Every child run of the planned sweeps, longest first so that the job slots finish together; writes
// each sweep's frozen scene unless nothing is to run.
std::vector<ChildRun> childRunsLongestFirst(FiguresContext& ctx, bool composeOnly) {
  std::vector<ChildRun> all;
  for (auto& [stem, s] : ctx.sweeps) {
    if (!composeOnly) writeFrozenScene(s.plan);
    all.insert(all.end(), s.plan.children.begin(), s.plan.children.end());
  }
  std::stable_sort(all.begin(), all.end(), [](const ChildRun& a, const ChildRun& b) { return a.cost > b.cost; });
  return all;
}

// The run phase that simulated something is recorded, so that a later --compose-only or all-reused
// invocation still reports what the whole paper cost; the latest record goes into ctx.lastRunPhase.
void recordRunPhase(FiguresContext& ctx, const RunnerResult& r) {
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
}

// Each sweep's aggregate.csv into ctx (rows, the runs' summed wall time), then the figures; returns how
// many figures could not be drawn.
int aggregateAndCompose(FiguresContext& ctx, std::vector<FigureOutput>& figs) {
  for (auto& [stem, s] : ctx.sweeps) {
    s.rows = writeAggregate(s.plan);
    for (const RunSummary& row : s.rows) {
      if (std::isfinite(row.runtime)) ctx.totalRunSeconds += row.runtime;
      if (!row.commit.empty()) ++ctx.runCommits[row.commit];
    }
  }
  fs::create_directories(ctx.outDir);
  figs = composeFigures(ctx);
  int problems = 0;
  for (const FigureOutput& f : figs) {
    for (const std::string& file : f.files) std::fprintf(stderr, "  wrote %s/%s\n", ctx.outDir.c_str(), file.c_str());
    for (const std::string& p : f.problems) std::fprintf(stderr, "  %s: %s\n", f.figure.c_str(), p.c_str()), ++problems;
  }
  return problems;
}

// The relative path from the report's folder to dir ("" when they are side by side).
std::string linkPrefix(const std::string& reportPath, const std::string& dir) {
  std::error_code ec;
  const fs::path reportDir = fs::absolute(reportPath).parent_path();
  std::string prefix = fs::relative(fs::absolute(dir), reportDir, ec).generic_string();
  if (ec || prefix.empty() || prefix == ".") return "";
  return prefix + "/";
}

// Compact copies of the composed PNG figures in ctx.docsFiguresDir (provenance chunks kept), for a report
// that is committed while outputs/ is not. A figure that cannot be copied is a problem, as a missing one.
int writeDocsFigures(const FiguresContext& ctx, std::vector<FigureOutput>& figs) {
  if (ctx.docsFiguresDir.empty()) return 0;
  fs::create_directories(ctx.docsFiguresDir);
  int problems = 0;
  for (FigureOutput& f : figs)
    for (const std::string& file : f.files) {
      if (file.size() < 4 || file.substr(file.size() - 4) != ".png") continue;
      try {
        writeShrunkCopy(ctx.outDir + "/" + file, ctx.docsFiguresDir + "/" + file, kDocsFigureWidth);
      } catch (const std::exception& e) {
        f.problems.push_back(std::string("compact copy not written: ") + e.what());
        std::fprintf(stderr, "  %s: compact copy not written: %s\n", f.figure.c_str(), e.what());
        ++problems;
      }
    }
  std::fprintf(stderr, "figures: compact copies of the images in %s\n", ctx.docsFiguresDir.c_str());
  return problems;
}

// The report with the command line's --set overrides stated at the top of its settings section (each
// sweep's frozen scene, sweep_scene.json, holds their resolved values).
std::string withOverrides(std::string report, const std::vector<std::string>& sets) {
  if (sets.empty()) return report;
  std::string line = "Every figure scene ran with the overrides";
  for (const std::string& s : sets) line += " `--set " + s + "`";
  line += " (applied before each sweep's own settings).\n\n";
  const std::string heading = "## Settings\n\n";
  const std::size_t at = report.find(heading);
  if (at == std::string::npos) return report + "\n" + line;
  return report.insert(at + heading.size(), line);
}

}  // namespace

int runFiguresCommand(const std::vector<std::string>& rawArgs) {
  const auto t0 = std::chrono::steady_clock::now();
  CliArgs args;
  FiguresContext ctx;
  parseFiguresArgs(rawArgs, args, ctx);
  ctx.outDir = args.value("--out", ctx.quick ? "outputs/paper-quick" : "outputs/paper");
  ctx.scenesDir = args.value("--scenes", defaultScenesDir());
  const bool allFigures = ctx.figures.size() == figureNames().size();
  const std::string reportPath =
      args.value("--report", (!ctx.quick && allFigures) ? std::string("REPRODUCTION.md") : ctx.outDir + "/REPRODUCTION.md");
  ctx.reportPath = reportPath;
  const bool composeOnly = args.has("--compose-only");
  // The committed report links committed images: by default the full report at the top of the repository
  // gets compact copies under docs/figures (next to it); any other report links outputs/ directly.
  const bool topReport = !args.options.count("--report") && !ctx.quick && allFigures;
  ctx.docsFiguresDir = args.value("--docs-figures", topReport ? "docs/figures" : "");
  // The top level of the repository holds the report alone (the design's layout); its twin joins the
  // other reports' twins in docs/. Any other report's twin lies beside it.
  ctx.twinPath = topReport ? std::string("docs/REPRODUCTION.json") : twinPath(reportPath);

  // Plan everything first: a bad scene or claims file fails here, before any run starts.
  const ClaimsFile claimsFile = readClaimsFile(args.value("--claims", defaultClaimsPath()));
  planFigures(ctx);
  const std::vector<ChildRun> all = childRunsLongestFirst(ctx, composeOnly);
  std::string names;
  for (const std::string& f : ctx.figures) names += (names.empty() ? "" : ",") + f;
  std::fprintf(stderr, "figures %s%s: %zu runs from %zu scenes into %s, %d at once\n", names.c_str(),
               ctx.quick ? " (quick)" : "", all.size(), ctx.sweeps.size(), ctx.outDir.c_str(), ctx.jobs);

  // --compose-only: draw from the run folders as they are (e.g. after a run elsewhere), run nothing.
  RunnerResult r;
  if (!composeOnly) r = runChildren(all, ctx.jobs, "/proc/self/exe", stderr, "figures");
  ctx.runWallSeconds = r.wallSeconds;
  ctx.failedRuns = r.failed;
  recordRunPhase(ctx, r);
  std::fprintf(stderr, "figures: runs %d completed, %d reused, %d failed in %s\n", r.completed, r.reused, r.failed,
               formatDuration(r.wallSeconds).c_str());
  if (r.interrupted) return runnerExitCode(r);

  std::vector<FigureOutput> figs;
  int problems = aggregateAndCompose(ctx, figs);
  problems += writeDocsFigures(ctx, figs);
  const std::vector<ClaimResult> claims = judgeClaims(claimsFile, measureClaims(ctx), measureClaims(ctx, ClaimWindow::early));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const FigureLinks links{linkPrefix(reportPath, ctx.docsFiguresDir.empty() ? ctx.outDir : ctx.docsFiguresDir),
                          linkPrefix(reportPath, ctx.outDir)};
  const ReportProvenance provenance = reportProvenance(ctx);
  const std::string claimsName = args.value("--claims", "scenes/claims.yaml");
  writeFileAtomic(reportPath, withOverrides(reproductionReport(ctx, figs, claims, links, provenance, claimsName, claimsFile.earlierReport, wall), ctx.sets));
  fs::create_directories(fs::absolute(ctx.twinPath).parent_path());
  writeFileAtomic(ctx.twinPath, jsonFileText(reproductionJson(ctx, claims, provenance, claimsFile.earlierReport)));
  std::fprintf(stderr, "figures: wrote %s and %s (%zu claims) in %s total\n", reportPath.c_str(),
               ctx.twinPath.c_str(), claims.size(), formatDuration(wall).c_str());
  for (const ClaimResult& c : claims)
    std::fprintf(stderr, "  %-13s %s\n", nameOf(c.judgement.verdict), c.claim->id.c_str());
  if (r.failed) return runnerExitCode(r);
  return problems ? kExitNumericalAbort : kExitOk;
}

}  // namespace saw
