#include "app/tools/regress_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "app/cli/command_usage.h"
#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/report/report_provenance.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/tools/regress_compare.h"
#include "app/tools/regress_manifest.h"
#include "app/tools/regress_report.h"
#include "app/tools/regress_run.h"
#include "app/tools/regress_suite.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

struct RegressRequest {
  bool record = false;
  std::string suitePath, baselineDir, outDir;
  bool allowStale = false, quiet = false;
};

RegressRequest parseRequest(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("expected record or check, then the suite file");
  RegressRequest r;
  if (args[0] != "record" && args[0] != "check")
    throw UsageError("expected record or check, found '" + args[0] + "'");
  r.record = args[0] == "record";
  CliArgs p;
  try {
    p = parseCliArgs(std::vector<std::string>(args.begin() + 1, args.end()), {"--baseline", "--out"},
                     {"--allow-stale", "--quiet"});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (p.positional.size() != 1)
    throw UsageError("expected one suite file, found " + std::to_string(p.positional.size()) + " arguments");
  if (p.all("--baseline").size() != 1) throw UsageError("--baseline DIR is required, once");
  if (r.record && (p.options.count("--out") || p.has("--allow-stale")))
    throw UsageError("--out and --allow-stale are options of check");
  r.suitePath = p.positional[0];
  r.baselineDir = p.value("--baseline", "");
  r.outDir = p.value("--out", "");
  r.allowStale = p.has("--allow-stale");
  r.quiet = p.has("--quiet");
  return r;
}

// Every case's scene with its overrides, before anything runs: bad input leaves nothing behind.
std::vector<CaseThreads> validateCases(const RegressSuite& suite) {
  std::vector<CaseThreads> threads;
  for (const RegressCase& c : suite.cases) threads.push_back({c.name, readCaseScene(suite, c).solver.threads});
  return threads;
}

ManifestCase recordedCase(const RegressCase& c, const CaseRun& run, int threads) {
  ManifestCase m;
  m.name = c.name;
  m.scene = c.sceneAsWritten;
  m.sets = c.sets;
  m.snapshots = c.snapshots;
  m.threads = threads;
  m.sceneHash = run.sceneHash;
  m.stateHash = run.stateHash;
  m.images = run.images;
  m.wallSeconds = run.wallSeconds;
  m.exitCode = run.exitCode;
  return m;
}

// The field files a case compares that its run did not write ("fields/fields_mean.csv, ...").
std::string missingFieldFiles(const RegressCase& c, const CaseRun& run) {
  std::string missing;
  for (const FieldTolerance& ft : c.tolerances.fields)
    if (!fs::is_regular_file(run.dir + "/fields/" + ft.file)) missing += (missing.empty() ? "fields/" : ", fields/") + ft.file;
  return missing;
}

// The kept files of one run: series.csv, the snapshots and the field files the case compares, into a
// fresh DIR/<case>/.
void keepCaseFiles(const RegressCase& c, const CaseRun& run, const std::string& caseDir) {
  fs::remove_all(caseDir);
  fs::create_directories(caseDir);
  writeFileAtomic(caseDir + "/series.csv", readFileOrEmpty(run.dir + "/series.csv"));
  for (const std::string& img : run.images) writeFileAtomic(caseDir + "/" + img, readFileOrEmpty(run.dir + "/" + img));
  if (!c.tolerances.fields.empty()) fs::create_directories(caseDir + "/fields");
  for (const FieldTolerance& ft : c.tolerances.fields)
    writeFileAtomic(caseDir + "/fields/" + ft.file, readFileOrEmpty(run.dir + "/fields/" + ft.file));
}

int record(const RegressRequest& req, const RegressSuite& suite, const std::vector<CaseThreads>& threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string work = req.baselineDir + "/.recording-" + std::to_string(getpid());
  RegressManifest m;
  m.suite = suite.name;
  m.suiteFile = suite.path;
  m.build = thisBuild();
  m.cpu = cpuModel();
  m.cores = std::thread::hardware_concurrency();
  m.recordedAt = utcTimestampNow();
  // Every case runs first; the baseline changes only when all of them ran to the end.
  std::vector<CaseRun> runs;
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    const RegressCase& c = suite.cases[i];
    const CaseRun run = runCase(c, work + "/" + c.name);
    if (run.exitCode != 0) {
      std::fprintf(stderr, "%srecord: case %s: the run ended with exit code %d; nothing recorded "
                           "(its outputs are in %s)\n", errorPrefix("regress").c_str(), c.name.c_str(), run.exitCode, run.dir.c_str());
      return run.exitCode;
    }
    if (const std::string missing = missingFieldFiles(c, run); !missing.empty()) {
      std::fprintf(stderr, "%srecord: %s: case %s compares %s, which its run did not write (the case's scene "
                           "or set must write output.fields with those frames); nothing recorded\n",
                   errorPrefix("regress").c_str(), suite.path.c_str(), c.name.c_str(), missing.c_str());
      return kExitBadInput;
    }
    if (!req.quiet)
      std::printf("ran  %s: %zu snapshots, state hash %s (%.1f s)\n", c.name.c_str(), run.images.size(),
                  run.stateHash.c_str(), run.wallSeconds);
    m.cases.push_back(recordedCase(c, run, threads[i].threads));
    runs.push_back(run);
  }
  for (std::size_t i = 0; i < runs.size(); ++i) keepCaseFiles(suite.cases[i], runs[i], req.baselineDir + "/" + suite.cases[i].name);
  writeFileAtomic(req.baselineDir + "/manifest.json", manifestJson(m));
  fs::remove_all(work);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("recorded %zu cases of %s into %s in %.1f s\n", m.cases.size(), suite.name.c_str(),
              req.baselineDir.c_str(), wall);
  return 0;
}

// Each case of the suite must be in the baseline.
void requireRecorded(const RegressSuite& suite, const RegressManifest& m, const RegressRequest& req) {
  for (const RegressCase& c : suite.cases) {
    if (m.find(c.name)) continue;
    std::string names;
    for (const ManifestCase& mc : m.cases) names += (names.empty() ? "" : ", ") + mc.name;
    throw std::runtime_error(req.suitePath + ": case " + c.name + " is not in the baseline " + req.baselineDir +
                             " (it holds " + names + "): record it with `sawtooth regress record " + req.suitePath +
                             " --baseline " + req.baselineDir + "`");
  }
}

int refuseStale(const RegressRequest& req, const std::vector<std::string>& why) {
  std::fprintf(stderr, "%scheck: the baseline %s is stale, so differences would not show a regression:\n",
               errorPrefix("regress").c_str(), req.baselineDir.c_str());
  for (const std::string& w : why) std::fprintf(stderr, "  %s\n", w.c_str());
  std::fprintf(stderr, "re-record it with `sawtooth regress record %s --baseline %s`, or compare anyway with "
                       "--allow-stale\n", req.suitePath.c_str(), req.baselineDir.c_str());
  return kExitStaleBaseline;
}

int check(const RegressRequest& req, const RegressSuite& suite, const std::vector<CaseThreads>& threads) {
  const RegressManifest m = readManifest(req.baselineDir + "/manifest.json");
  requireRecorded(suite, m, req);
  RegressReport rep{suite.name, suite.path, req.baselineDir, &m, thisBuild(), staleReasons(m, thisBuild(), threads),
                    {}};
  if (!rep.staleNotes.empty() && !req.allowStale) return refuseStale(req, rep.staleNotes);
  const std::string out = req.outDir.empty() ? "outputs/regress/" + suite.name : req.outDir;
  fs::remove_all(out + "/images");
  int failed = 0;
  for (const RegressCase& c : suite.cases) {
    const CaseRun run = runCase(c, out + "/runs/" + c.name);
    const std::string baseDir = req.baselineDir + "/" + c.name;
    rep.cases.push_back(compareCase(c, *m.find(c.name), baseDir, run, out + "/images/" + c.name));
    failed += rep.cases.back().pass() ? 0 : 1;
    std::printf("%s\n", rep.cases.back().summaryLine().c_str());
    std::fflush(stdout);
  }
  const std::string html = writeRegressReport(rep, out);
  std::printf("%s: %d of %zu cases regressed%s; report %s\n", suite.name.c_str(), failed, suite.cases.size(),
              rep.staleNotes.empty() ? "" : " (stale baseline)", html.c_str());
  return failed ? kExitDiffers : kExitOk;
}

}  // namespace

int runRegressCommand(const std::vector<std::string>& args) {
  const RegressRequest req = parseRequest(args);
  const RegressSuite suite = readRegressSuite(req.suitePath);
  const std::vector<CaseThreads> threads = validateCases(suite);
  return req.record ? record(req, suite, threads) : check(req, suite, threads);
}

}  // namespace saw
