// `sawtooth tradeoff observables`: run (--run) what the observable trade-off plan still lacks, through
// `sweep` with one records folder per scene and setting, then reduce every recorded run and write the
// report, its CSV twin, the Pareto plot and the evidence file for `check --tolerance`.
#include "app/studies/tradeoff_observables_command.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/report/report_provenance.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/scene/claims_reader.h"
#include "app/scene/scene_reader.h"
#include "app/studies/figures_plan.h"
#include "app/studies/sweep_command.h"
#include "app/studies/sweep_plan.h"
#include "app/studies/sweep_records.h"
#include "app/studies/tradeoff_observables_report.h"
#include "render/io_error.h"
#include "render/png_io.h"

namespace saw {
namespace fs = std::filesystem;
namespace {

// Which names of `all` the option selects (all of them without it); an unknown name is a usage error.
std::vector<bool> selection(const CliArgs& args, const std::string& option, const std::vector<std::string>& all) {
  std::vector<bool> chosen(all.size(), !args.options.count(option));
  for (const std::string& name : splitCommaList(args.value(option, ""))) {
    bool found = false;
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all[k] == name) chosen[k] = found = true;
    if (!found) {
      std::string names;
      for (const std::string& a : all) names += (names.empty() ? "" : ", ") + a;
      throw UsageError(option + ": no '" + name + "' in the plan (one of " + names + ")");
    }
  }
  return chosen;
}

struct Paths {
  std::string scene, out, records;
};

Paths pathsOf(const std::string& sceneName, const std::string& setting, const std::string& outRoot,
              const std::string& recordsRoot) {
  return {sourceTreeFile("scenes/tradeoff/" + sceneName + ".yaml"), outRoot + "/" + sceneName + "/" + setting,
          recordsRoot + "/" + sceneName + "/" + setting};
}

// The completed runs of one ensemble: its run folders where complete, else its records.
SettingRuns gatherRuns(const Paths& p, const NumericalSetting& setting, bool quick) {
  const SweepPlan plan = planSweep(p.scene, p.out, setting.sets, quick);
  SettingRuns r;
  r.planned = static_cast<int>(plan.runs.size());
  std::vector<std::string> expected;
  for (const ChildRun& c : plan.children) expected.push_back(c.expectedHash);
  const std::vector<RunSummary> rows = aggregateSweep(plan.spec, plan.runs, plan.outDir, expected);
  const bool sameSweep = recordsOfThisSweep(p.records, plan.frozenText);
  // A records folder of another sweep scene is read (its records count as stale), never written.
  const bool ours = sameSweep || !fs::exists(p.records + "/sweep_scene.json");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].completed()) {
      // A finished folder refreshes its record (older records lack later fields, such as q0).
      if (ours) {
        writeRecordsScene(p.records, plan.frozenText);
        writeSweepRecord(p.records, rows[i], expected[i]);
      }
      r.rows.push_back(rows[i]);
      continue;
    }
    bool stale = false;
    if (std::optional<RunSummary> rec = readSweepRecord(p.records, rows[i].folder, expected[i], sameSweep, &stale))
      r.rows.push_back(*rec);
    r.stale += stale;
  }
  const Scene scene = readScene(p.scene, plan.spec.overrides);
  r.simulatedSecondsPerRun = scene.solver.duration + scene.solver.settleTime;
  for (const Species& sp : scene.species) r.beads += sp.count;
  return r;
}

}  // namespace

int runTradeoffObservablesCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  int jobs = 1;
  try {
    args = parseCliArgs(rawArgs, {"--out", "--records", "--jobs", "--settings", "--scenes", "--docs", "--docs-figures"},
                        {"--run", "--quick"});
    if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    jobs = static_cast<int>(integerOption("--jobs", args.value("--jobs", std::to_string(hw)), 1, 4096));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const bool quick = args.has("--quick");
  const ObservablesPlan& plan = observablesPlan();
  const std::string outRoot = args.value("--out", quick ? "outputs/tradeoff_observables_quick" : "outputs/tradeoff_observables");
  const std::string recordsRoot = args.value("--records", quick ? outRoot + "/records" : "docs/tradeoff/observables");
  std::vector<std::string> settingNames, sceneNames;
  for (const NumericalSetting& s : plan.settings) settingNames.push_back(s.name);
  for (const ObservableScene& s : plan.scenes) sceneNames.push_back(s.name);
  const std::vector<bool> useSetting = selection(args, "--settings", settingNames);
  const std::vector<bool> useScene = selection(args, "--scenes", sceneNames);

  int code = kExitOk;
  if (args.has("--run"))
    for (std::size_t s = 0; s < plan.scenes.size(); ++s)
      for (std::size_t k = 0; k < plan.settings.size(); ++k) {
        if (!useScene[s] || !useSetting[k] || !plan.scenes[s].runsAt(plan.settings[k].name)) continue;
        const Paths p = pathsOf(plan.scenes[s].name, plan.settings[k].name, outRoot, recordsRoot);
        std::vector<std::string> sweepArgs{p.scene, "--jobs", std::to_string(jobs), "--out", p.out, "--records", p.records,
                                           "--quiet"};
        for (const std::string& set : plan.settings[k].sets) sweepArgs.insert(sweepArgs.end(), {"--set", set});
        if (quick) sweepArgs.push_back("--quick");
        std::fprintf(stderr, "tradeoff observables: %s at %s\n", plan.scenes[s].name.c_str(), plan.settings[k].name.c_str());
        const int c = runSweepCommand(sweepArgs);
        if (signalOfExit(c) != 0) return c;  // interrupted: stop here, the records so far stay
        if (c != kExitOk) code = c;
      }

  // Every ensemble of the plan is reduced (the selection chooses what runs, not what the report shows).
  std::vector<std::vector<SettingRuns>> runs(plan.scenes.size());
  ObservablesReportInfo info;
  for (std::size_t s = 0; s < plan.scenes.size(); ++s)
    for (const NumericalSetting& setting : plan.settings) {
      if (!plan.scenes[s].runsAt(setting.name)) {
        runs[s].push_back({});  // not in the plan: no runs planned, none missing
        continue;
      }
      runs[s].push_back(gatherRuns(pathsOf(plan.scenes[s].name, setting.name, outRoot, recordsRoot), setting, quick));
      const SettingRuns& r = runs[s].back();
      if (static_cast<int>(r.rows.size()) < r.planned)
        info.missing.push_back(plan.scenes[s].name + " at " + setting.name + ": " + std::to_string(r.rows.size()) +
                               " of " + std::to_string(r.planned) + " runs");
    }
  const ObservablesResults results = reduceObservables(plan, runs);
  const std::vector<SettingClaim> claims = judgeClaimsPerSetting(plan, runs, readClaimsFile(defaultClaimsPath()));

  std::map<std::string, int> commits;
  for (const std::string& c : results.runCommits) ++commits[c.empty() ? "unknown" : c];
  const std::string docs = args.value("--docs", "");
  std::vector<std::string> written{outRoot, recordsRoot};
  if (!docs.empty()) written.push_back(docs);
  info.provenance = currentProvenance(commits, written);
  info.command = "sawtooth tradeoff observables --run --jobs 2 --docs docs/TRADEOFF.md --docs-figures docs/figures";
  // The figure scenes' setting, read from one of them (paper_common.yaml sets it for all).
  const std::string figureScene = sourceTreeFile("scenes/fig2_horizontal.yaml");
  info.defaultSetting = settingOfScene(figureScene, {}, readScene(figureScene));
  if (info.defaultSetting.empty()) info.defaultSetting = "none of the plan's settings";
  // The margins were first fixed with the plan (the commit that added its file); a later change of one
  // is a commit that changed a "kXxxMargin = " line.
  const std::string planFile = sourceTreeFile("app/studies/tradeoff_observables.cpp");
  const std::string touched =
      shellOutput("git log --format=%h -G 'k[A-Za-z0-9]*Margin = ' -- " + planFile + " 2>/dev/null | tr '\\n' ' '");
  const std::string added = shellOutput("git log --diff-filter=A --format=%h -- " + planFile + " 2>/dev/null | tail -1");
  info.marginsCommit = added.empty() ? "app/studies/tradeoff_observables.cpp"
                       : "commit " + added + ", when the plan was added" +
                             (touched.empty() ? std::string()
                                              : " (the commits that touched a margin's line since, which `git log -p "
                                                "-G 'Margin = '` on app/studies/tradeoff_observables.cpp shows: " +
                                                    touched + ")");

  fs::create_directories(outRoot);
  const std::string plot = outRoot + "/observables_pareto.png";
  bool plotted = false;
  try {
    observablesParetoPlot(plan, results, plot);
    plotted = true;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "tradeoff observables: no plot: %s\n", e.what());
  }
  const std::string docsFigures = args.value("--docs-figures", "");
  if (plotted && !docsFigures.empty()) {
    fs::create_directories(docsFigures);
    writeShrunkCopy(plot, docsFigures + "/tradeoff_observables.png", kDocsFigureWidth);
  }
  info.plotLink = !plotted ? "" : !docsFigures.empty() ? "figures/tradeoff_observables.png" : "observables_pareto.png";
  const std::string md = observablesMarkdown(plan, results, claims, info);
  writeFileAtomic(outRoot + "/observables.md", md);
  writeFileAtomic(outRoot + "/observables.csv", observablesCsv(plan, results));
  // The JSON twin of the report is the evidence itself; the copy beside the records is what check reads.
  const std::string evidence = observablesEvidence(plan, results, info.provenance).dump(2) + "\n";
  writeFileAtomic(outRoot + "/observables.json", evidence);
  fs::create_directories(recordsRoot);
  writeFileAtomic(recordsRoot + "/evidence.json", evidence);
  if (!docs.empty()) replaceObservablesSection(docs, md);
  std::fprintf(stderr, "tradeoff observables: %d of %d runs recorded; wrote %s/observables.md, observables.csv, observables.json, %s/evidence.json%s\n",
               results.runsDone, results.runsPlanned, outRoot.c_str(), recordsRoot.c_str(),
               docs.empty() ? "" : (" and the section of " + docs).c_str());
  return code;
}

}  // namespace saw
