#include "app/studies/validate_command.h"

#include <sys/utsname.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/interchange/liggghts_dump.h"
#include "app/report/json_table.h"
#include "app/report/report_provenance.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/scene/scene_reader.h"
#include "app/scene/units.h"
#include "app/studies/sweep_runner.h"
#include "app/studies/validate_records.h"
#include "app/studies/validate_report.h"
#include "app/studies/validate_tables.h"
#include "sim/contact_params.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

struct ValidateOptions {
  std::string scenePath, outDir, reportPath;
  std::vector<std::string> sets;
  std::vector<int> sizes = {500, 1000, 2000, 4000};
  int jobs = 1, seeds = 3;
  double duration = 20;
  long speedSteps = 5000;
  bool quick = false, noSpeed = false, reportOnly = false, speedOnly = false, fromRecords = false;
};

std::string sourceFile(const std::string& rel) {
  if (fs::exists(rel)) return rel;
  return std::string(SAWTOOTH_SOURCE_DIR) + "/" + rel;
}

ValidateOptions parseOptions(const std::vector<std::string>& raw) {
  ValidateOptions o;
  try {
    const CliArgs a = parseCliArgs(raw, {"--out", "--jobs", "--report", "--seeds", "--duration", "--scene", "--sizes",
                                         "--speed-steps", "--set"},
                                   {"--quick", "--no-speed", "--report-only", "--speed-only", "--from-records"});
    if (a.positional.empty() || a.positional[0] != "liggghts")
      throw std::invalid_argument("expected the code to validate against: 'liggghts' (sawtooth validate liggghts ...)");
    if (a.positional.size() > 1) throw std::invalid_argument("unexpected argument '" + a.positional[1] + "'");
    o.quick = a.has("--quick"), o.noSpeed = a.has("--no-speed"), o.reportOnly = a.has("--report-only");
    o.speedOnly = a.has("--speed-only"), o.fromRecords = a.has("--from-records");
    if (o.speedOnly && (o.noSpeed || o.reportOnly))
      throw std::invalid_argument("--speed-only cannot be combined with --no-speed or --report-only");
    if (o.fromRecords && (o.speedOnly || o.reportOnly || o.quick))
      throw std::invalid_argument("--from-records cannot be combined with --speed-only, --report-only or --quick");
    // --quick: 3 seeds of 5 s and shorter speed runs, a smoke version whose shaking verdicts are not the
    // study's; the full size is the default.
    if (o.quick) o.duration = 5, o.speedSteps = 3000;
    const std::string j = a.value("--jobs", std::to_string(std::max(1u, std::thread::hardware_concurrency())));
    o.jobs = static_cast<int>(integerOption("--jobs", j, 1, 4096));
    o.seeds = static_cast<int>(integerOption("--seeds", a.value("--seeds", std::to_string(o.seeds)), 1, 100));
    o.speedSteps = integerOption("--speed-steps", a.value("--speed-steps", std::to_string(o.speedSteps)), 100, 100000000);
    if (a.options.count("--duration")) {
      const std::string t = a.value("--duration", "");
      try {
        o.duration = parseQuantity(t, Quantity::Time);
      } catch (const std::exception& e) {
        throw std::invalid_argument("--duration expects a time such as 20s or '5 s', found '" + t + "'");
      }
      if (!(o.duration > 0) || o.duration > 1e4)
        throw std::invalid_argument("--duration expects a time from 0 to 10000 s, found '" + t + "'");
    }
    if (a.options.count("--sizes")) {
      o.sizes.clear();
      for (const std::string& item : splitCommaList(a.value("--sizes", "")))
        o.sizes.push_back(static_cast<int>(integerOption("--sizes", item, 2, 100000)));
      if (o.sizes.empty()) throw std::invalid_argument("--sizes expects a comma-separated list of bead counts");
    }
    o.sets = a.all("--set");
    o.scenePath = fs::absolute(a.value("--scene", sourceFile("scenes/validation/matched.yaml"))).string();
    o.outDir = a.value("--out", "outputs/validation");
    o.reportPath = a.value("--report", o.quick ? o.outDir + "/VALIDATION.md" : std::string("docs/VALIDATION.md"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return o;
}

std::string machineLine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  utsname u{};
  uname(&u);
  return std::to_string(std::thread::hardware_concurrency()) + " cores (" + (model.empty() ? "unknown CPU" : model) +
         "), " + u.sysname + " " + u.release + ", shared with other work";
}

std::string displayedDir(const std::string& dir) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(dir), fs::current_path(), ec);
  if (!ec && !rel.empty() && rel.begin()->string() != "..") return rel.generic_string();
  const fs::path abs = fs::absolute(dir).lexically_normal();
  return (abs.parent_path().filename() / abs.filename()).generic_string();
}

// The impacts in both codes: Sawtooth in process, LIGGGHTS as one run in OUT/impacts (reused when its
// deck is unchanged and its dump is there).
std::vector<ImpactRow> impacts(const ValidateOptions& o, const std::string& liggghts, std::string& note) {
  const Scene scene = readScene(o.scenePath, o.sets);
  const int steel = 0;
  const std::vector<ImpactCase> cases = impactCases(scene, 0.5, steel, {10, 20, 30, 45, 60});
  Scene kondic = scene;
  kondic.model.wallTangential = WallTangentialLaw::Kondic;
  const ContactTable table = buildContactTable(scene);
  std::vector<ImpactRow> rows;
  for (const ImpactCase& c : cases) {
    ImpactRow r;
    r.c = c;
    r.sawtooth = sawtoothImpact(scene, c);
    if (c.b < 0) r.kondic = sawtoothImpact(kondic, c);
    r.mu = c.b < 0 ? table.wall[c.a].muDynamic : table.of(c.a, c.b).muDynamic;
    r.tableE = c.b < 0 ? table.wall[c.a].restitution : table.of(c.a, c.b).restitution;
    rows.push_back(r);
  }
  if (liggghts.empty()) {
    note = "`liggghts` was not found: the LIGGGHTS column is empty.";
    return rows;
  }
  const std::string dir = fs::absolute(o.outDir).string() + "/impacts";
  const ImpactDeck deck = liggghtsImpactDeck(scene, cases);
  const std::string dumpName = "dump." + std::to_string(kImpactSteps) + ".impacts", dump = dir + "/" + dumpName;
  const std::string error = runLiggghtsDeckOnce(liggghts, dir, "in.impacts", deck.deck, "impacts.data", deck.data, dumpName);
  if (!error.empty()) {
    note = "The impacts: " + error + ".";
    return rows;
  }
  const std::vector<DumpFrame> frames = readDumpFrames({dump});
  const std::vector<ImpactResult> lig = liggghtsImpactResults(scene, cases, frames.back());
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].liggghts = lig[k];
  return rows;
}

SpeedSetup speedSetup(const ValidateOptions& o, const std::string& liggghts, const std::string& mpirun, bool cacheOnly) {
  SpeedSetup su;
  su.scenePath = o.scenePath;
  su.outDir = fs::absolute(o.outDir).string();
  su.sets = o.sets;
  su.sizes = o.sizes;
  su.steps = o.speedSteps;
  su.liggghts = liggghts;
  su.mpirun = mpirun;
  su.cacheOnly = cacheOnly;
  return su;
}

}  // namespace

namespace {

// The report, its twin and (from measurements) the records, each written atomically; the plots beside.
void writeReportFiles(const ValidateOptions& o, ValidationData& d) {
  const fs::path report = fs::absolute(o.reportPath);
  const std::string plotDir = (report.parent_path() / "validation").string();
  const std::string twin = twinPath(report.string()), records = validationRecordsPath(report.string());
  std::map<std::string, int> commits;
  for (const UnitResult& u : d.units)
    for (const RunValues* v : {&u.sawtooth, &u.liggghts, &u.paper})
      if (v->completed() && !v->commit.empty()) ++commits[v->commit];
  d.provenance = currentProvenance(commits, {report.string(), twin, plotDir});
  fs::create_directories(fs::path(records).parent_path());
  if (!d.fromRecords) writeFileAtomic(records, jsonFileText(validationRecords(d)));
  const ValidationTables tables = validationTables(d);
  writeFileAtomic(report.string(), validationReport(d, tables, plotDir, "validation/"));
  writeFileAtomic(twin, jsonFileText(validationJson(d, tables)));
  std::fprintf(stderr, "validate: wrote %s, %s%s and the plots in %s\n", o.reportPath.c_str(), twin.c_str(),
               d.fromRecords ? "" : (", " + records).c_str(), plotDir.c_str());
}

}  // namespace

int runValidateCommand(const std::vector<std::string>& raw) {
  const ValidateOptions o = parseOptions(raw);
  const Scene scene = readScene(o.scenePath, o.sets);  // a bad scene or --set: exit 2 before anything runs
  ValidationData d;
  d.command = "sawtooth validate liggghts";
  for (const std::string& a : raw)
    if (a != "liggghts") d.command += " " + (a.find(' ') == std::string::npos ? a : "'" + a + "'");
  d.scenePath = "scenes/validation/" + fs::path(o.scenePath).filename().string();
  d.outDisplay = displayedDir(o.outDir);
  d.commit = buildCommitLabel();
  d.machine = machineLine();
  d.date = utcTimestampNow();
  if (o.fromRecords) {
    std::vector<ValidationUnit> recorded;
    const std::string path = validationRecordsPath(fs::absolute(o.reportPath).string());
    try {
      readValidationRecords(path, d, recorded);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "validate: %s\n", e.what());
      return kExitBadInput;
    }
    d.fromRecords = true;
    d.liggghtsFound = true;
    d.speedNote = "Not measured (--from-records: speed is not recorded).";
    writeReportFiles(o, d);
    return 0;
  }
  const std::string liggghts = findOnPath("liggghts"), mpirun = findOnPath("mpirun");
  if (liggghts.empty()) std::fprintf(stderr, "validate: liggghts not found on PATH: Sawtooth's side only\n");
  const std::vector<ValidationCase> cases = validationCases(o.duration);
  const std::vector<ValidationUnit> units = validationUnits(cases, o.seeds, o.outDir, o.sets);
  fs::create_directories(o.outDir);
  d.seeds = o.seeds;
  d.duration = o.duration;
  d.liggghtsFound = !liggghts.empty();
  d.cases = cases;
  d.cellLength = scene.container.length();
  d.diameter = scene.species.front().diameter;
  d.speedSteps = o.speedSteps;

  RunnerResult r1, r2;
  std::fprintf(stderr, "validate: impacts and the rolling bead in both codes\n");
  d.impacts = impacts(o, liggghts, d.impactNote);  // a LIGGGHTS run of the impacts is reused when there
  d.rolling = rollingComparison(scene, liggghts, o.outDir, d.rollingNote);
  if (!o.reportOnly) {
    // Speed before the long runs: short timed runs, one at a time, on a machine this study leaves idle.
    if (!o.noSpeed) {
      if (liggghts.empty()) d.speedNote = "`liggghts` was not found: no speed comparison.";
      d.speed = measureSpeed(speedSetup(o, liggghts, mpirun, false), d.speedMeasured);
    }
    importFinishedLiggghts(o.scenePath, units);
    const std::vector<ChildRun> exports = o.speedOnly ? std::vector<ChildRun>{} : exportChildren(o.scenePath, units);
    r1 = runChildren(exports, o.jobs, "/proc/self/exe", stderr, "validate (exports)");
    if (!r1.interrupted && !o.speedOnly) {
      const std::vector<ChildRun> runs = runChildrenOf(o.scenePath, units, liggghts);
      int toMake = 0;
      for (const ChildRun& c : runs) toMake += !runIsDone(c);
      std::fprintf(stderr, "validate: %zu runs (%d to make), %d at once, into %s\n", runs.size(), toMake, o.jobs,
                   o.outDir.c_str());
      r2 = runChildren(runs, o.jobs, "/proc/self/exe", stderr, "validate (runs)");
      importFinishedLiggghts(o.scenePath, units);
    }
  } else {
    importFinishedLiggghts(o.scenePath, units);  // a LIGGGHTS run that finished after its study stopped
    if (!o.noSpeed) d.speed = measureSpeed(speedSetup(o, liggghts, mpirun, true), d.speedMeasured);
  }
  if (d.speed.empty() && d.speedNote.empty()) d.speedNote = "Not measured (--no-speed, or --report-only without a measurement).";
  for (const ValidationUnit& u : units) {
    UnitResult ur;
    ur.unit = &u;
    ur.sawtooth = sawtoothRunValues(u.sawtoothDir(), *u.vcase, o.duration);
    ur.liggghts = liggghtsRunValues(u.exportDir(), *u.vcase, o.duration);
    if (!u.vcase->bed) ur.paper = sawtoothRunValues(u.paperDir(), *u.vcase, o.duration);
    d.units.push_back(ur);
  }
  writeReportFiles(o, d);
  if (r1.interrupted || r2.interrupted) return runnerExitCode(r1.interrupted ? r1 : r2);
  if (r1.failed || r2.failed) return runnerExitCode(r1.failed ? r1 : r2);
  return 0;
}

}  // namespace saw
