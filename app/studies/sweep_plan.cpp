#include "app/studies/sweep_plan.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/sweep_records.h"
#include "sim/hash.h"

namespace saw {
namespace {

std::string absolutePath(const std::string& p) {
  std::string a = std::filesystem::absolute(p).lexically_normal().string();
  while (a.size() > 1 && a.back() == '/') a.pop_back();
  return a;
}

// The part of a plan that decides what its runs are and how they are aggregated, as the JSON of
// sweep_plan.json without the plan hash; the plan hash is taken of its text.
nlohmann::ordered_json planJson(const SweepPlan& p) {
  nlohmann::ordered_json j;
  j["scene_hash"] = frozenSceneHash(p);
  j["average_from_s"] = p.spec.averageFrom;
  // Only where set, so that the plans (and hashes) of sweeps without it are what they were.
  if (p.spec.earlyTo > 0) j["early_window_s"] = {p.spec.earlyFrom, p.spec.earlyTo};
  j["render"] = p.spec.render;
  j["axes"] = nlohmann::ordered_json::array();
  for (const SweepAxis& a : p.spec.axes) j["axes"].push_back({{"name", a.name}, {"keys", a.keys}, {"values", a.values}});
  j["seeds"] = p.spec.seeds;
  j["runs"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < p.runs.size(); ++i)
    j["runs"].push_back({{"folder", p.runs[i].folder},
                         {"axis_values", p.runs[i].axisValues},
                         {"seed", p.runs[i].seed},
                         {"overrides", p.runs[i].overrides},
                         {"scene_hash", p.children[i].expectedHash}});
  return j;
}

}  // namespace

std::string frozenSceneHash(const SweepPlan& plan) { return sceneHashHex(plan.frozenText); }

SweepPlan planSweep(const std::string& scenePath, const std::string& outDir, const std::vector<std::string>& sets,
                    bool quick) {
  SweepPlan p;
  p.spec = readSweepSpec(scenePath, sets, quick);
  p.runs = expandSweep(p.spec);
  p.outDir = absolutePath(outDir);
  p.frozenPath = p.outDir + "/sweep_scene.json";
  const Scene base = readSceneFromString(p.spec.sceneText, scenePath, p.spec.overrides);
  p.frozenText = resolvedSceneJson(base);
  for (const SweepRun& r : p.runs) {
    ChildRun c;
    c.dir = p.outDir + "/" + r.folder;
    // The frozen scene already holds the sweep-wide overrides; the child gets the axis values and seed.
    const std::vector<std::string> own(r.overrides.begin() + static_cast<long>(p.spec.overrides.size()),
                                       r.overrides.end());
    // --continue: a rerun (sweep again, a resubmitted job) skips a finished run and resumes an
    // interrupted one from its checkpoint; --log: its progress and final line, whatever --quiet says.
    c.args = {"run", p.frozenPath, "--out", c.dir, "--continue"};
    for (const std::string& o : own) c.args.insert(c.args.end(), {"--set", o});
    if (!p.spec.render) c.args.push_back("--no-render");
    c.args.insert(c.args.end(), {"--log", c.dir + "/log.txt", "--quiet"});
    Scene s = readSceneFromString(p.frozenText, p.frozenPath, own);
    if (!p.spec.render) s.output.render = false;
    c.expectedHash = sceneHashHex(resolvedSceneJson(s));
    int beads = 0;
    for (const Species& sp : s.species) beads += sp.count;
    c.cost = (s.solver.duration + s.solver.settleTime) * beads;
    c.duration = s.solver.duration;
    c.steps = (s.solver.duration + s.solver.settleTime) / s.solver.dt;
    c.beads = static_cast<std::size_t>(beads);
    c.threads = s.solver.threads;
    p.children.push_back(std::move(c));
  }
  p.planHash = fnv1a64Hex(planJson(p).dump());
  return p;
}

void writeFrozenScene(const SweepPlan& plan) {
  std::filesystem::create_directories(plan.outDir);
  writeFileAtomic(plan.frozenPath, plan.frozenText);
  nlohmann::ordered_json j;
  j["plan_hash"] = plan.planHash;
  j["scene"] = absolutePath(plan.spec.scenePath);
  j["overrides"] = plan.spec.overrides;
  const nlohmann::ordered_json content = planJson(plan);
  for (const auto& [k, v] : content.items()) j[k] = v;
  writeFileAtomic(plan.outDir + "/sweep_plan.json", jsonFileText(j));
}

SweepPlan readFrozenPlan(const std::string& outDir) {
  SweepPlan p;
  p.outDir = absolutePath(outDir);
  p.frozenPath = p.outDir + "/sweep_scene.json";
  const std::string planPath = p.outDir + "/sweep_plan.json";
  auto bad = [&](const std::string& found, const std::string& note) {
    return SceneError(planPath, 0, 0, "", "the frozen plan of a sweep (written with its runs or job files)", found,
                      note);
  };
  const nlohmann::json j = readJsonFileOrNull(planPath);
  if (j.is_null())
    throw bad(std::filesystem::exists(planPath) ? "a file that is not JSON" : "no such file",
              "generate the sweep's runs or job files into " + p.outDir + " first");
  std::ifstream in(p.frozenPath, std::ios::binary);
  if (!in) throw bad("no " + std::string("sweep_scene.json beside it"), "cannot read " + p.frozenPath);
  p.frozenText.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  try {
    p.spec.scenePath = j.at("scene").get<std::string>();
    p.spec.overrides = j.at("overrides").get<std::vector<std::string>>();
    p.spec.averageFrom = j.at("average_from_s").get<double>();
    if (j.contains("early_window_s")) {
      p.spec.earlyFrom = j.at("early_window_s").at(0).get<double>();
      p.spec.earlyTo = j.at("early_window_s").at(1).get<double>();
    }
    p.spec.render = j.at("render").get<bool>();
    p.spec.hasSweepBlock = true;
    for (const auto& a : j.at("axes"))
      p.spec.axes.push_back({a.at("name").get<std::string>(), a.at("keys").get<std::vector<std::string>>(),
                             a.at("values").get<std::vector<std::string>>(), 0});
    p.spec.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    for (const auto& r : j.at("runs")) {
      SweepRun run;
      run.folder = r.at("folder").get<std::string>();
      run.axisValues = r.at("axis_values").get<std::vector<std::string>>();
      run.seed = r.at("seed").get<std::uint64_t>();
      run.overrides = r.at("overrides").get<std::vector<std::string>>();
      ChildRun c;
      c.dir = p.outDir + "/" + run.folder;
      c.expectedHash = r.at("scene_hash").get<std::string>();
      p.runs.push_back(std::move(run));
      p.children.push_back(std::move(c));
    }
    p.planHash = j.at("plan_hash").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw bad("a damaged plan", e.what());
  }
  if (fnv1a64Hex(planJson(p).dump()) != p.planHash)
    throw bad("a plan that does not match its hash",
              "sweep_plan.json or sweep_scene.json was edited after the sweep was planned (plan hash " + p.planHash +
                  ")");
  return p;
}

std::vector<RunSummary> writeAggregate(const SweepPlan& plan, bool includeIncomplete, const std::string& recordsDir) {
  std::vector<std::string> expected;
  for (const ChildRun& c : plan.children) expected.push_back(c.expectedHash);
  std::vector<RunSummary> rows = aggregateSweep(plan.spec, plan.runs, plan.outDir, expected, includeIncomplete);
  const bool sameSweep = !recordsDir.empty() && recordsOfThisSweep(recordsDir, plan.frozenText);
  for (std::size_t i = 0; !recordsDir.empty() && i < rows.size(); ++i) {
    const std::string hash = i < expected.size() ? expected[i] : std::string();
    if (rows[i].completed()) {
      writeRecordsScene(recordsDir, plan.frozenText);
      writeSweepRecord(recordsDir, rows[i], hash);
    } else if (std::optional<RunSummary> recorded = readSweepRecord(recordsDir, rows[i].folder, hash, sameSweep)) {
      recorded->axisValues = rows[i].axisValues;
      rows[i] = std::move(*recorded);
    }
  }
  std::filesystem::create_directories(plan.outDir);
  writeFileAtomic(plan.outDir + "/aggregate.csv", aggregateCsv(plan.spec, rows));
  return rows;
}

}  // namespace saw
