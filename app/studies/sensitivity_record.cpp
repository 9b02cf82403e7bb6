#include "app/studies/sensitivity_record.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/report/json_table.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/scene/enum_names.h"
#include "app/scene/scene_equivalence.h"
#include "sim/hash.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

constexpr const char* kFormat = "sawtooth sensitivity point record 3";
constexpr const char* kFormat2 = "sawtooth sensitivity point record 2";
constexpr const char* kFormat1 = "sawtooth sensitivity point record 1";

// Per sweep of the point: its frozen scene reduced to what decides the series (app/scene/scene_equivalence.h)
// and its runs' folders (axis values and seeds), so a later version can tell whether it plans the same runs.
nlohmann::ordered_json pointScenes(const SensitivityPoint& point, nlohmann::ordered_json& folders) {
  nlohmann::ordered_json scenes = nlohmann::ordered_json::object();
  folders = nlohmann::ordered_json::object();
  for (const auto& [stem, s] : point.ctx.sweeps) {
    scenes[stem] = seriesSceneJson(s.plan.frozenText);
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const ChildRun& c : s.plan.children) list.push_back(fs::path(c.dir).filename().string());
    folders[stem] = list;
  }
  return scenes;
}

// Whether the record's runs are the point's planned runs although the key differs: the same sweeps and run
// folders, and each recorded scene the planned one but for keys added since at their defaults. Empty: they
// are; else what differs.
std::string recordedRunsDiffer(const nlohmann::json& j, const SensitivityPoint& point, std::vector<std::string>& added) {
  if (!j.contains("scenes") || !j.contains("run_folders")) return "the record keeps no scenes to compare";
  nlohmann::ordered_json folders;
  const nlohmann::ordered_json planned = pointScenes(point, folders);
  const nlohmann::ordered_json recorded = nlohmann::ordered_json(j.at("scenes"));
  if (nlohmann::ordered_json(j.at("run_folders")) != folders) return "other runs (sweeps, axis values or seeds)";
  for (const auto& [stem, scene] : planned.items()) {
    if (!recorded.contains(stem)) return "no recorded scene of " + stem;
    const SceneComparison c = compareRecordedScene(recorded.at(stem), scene);
    if (!c.difference.empty()) return stem + ": " + c.difference;
    for (const std::string& a : c.added)
      if (std::find(added.begin(), added.end(), a) == added.end()) added.push_back(a);
  }
  return "";
}

}  // namespace

std::string pointKey(const SensitivityPoint& point) {
  std::string text;
  for (const auto& [stem, s] : point.ctx.sweeps)
    for (const ChildRun& c : s.plan.children)
      text += stem + "/" + fs::path(c.dir).filename().string() + " " + c.expectedHash + "\n";
  return fnv1a64Hex(text);
}

std::string pointRecordPath(const std::string& recordDir, const SensitivityPoint& point) {
  return recordDir + "/" + point.folder + ".json";
}

void writePointRecord(const std::string& recordDir, const PointResult& r) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["point"] = r.point->folder;
  nlohmann::ordered_json coords = nlohmann::ordered_json::object();
  for (const auto& [name, label] : r.point->coords) coords[name] = label;
  j["coords"] = coords;
  j["key"] = pointKey(*r.point);
  j["runs"] = r.runsTotal;
  j["run_commits"] = r.commits;
  j["run_seconds"] = r.runSeconds;
  nlohmann::ordered_json folders;
  j["scenes"] = pointScenes(*r.point, folders);
  j["run_folders"] = folders;
  nlohmann::ordered_json claims = nlohmann::ordered_json::object();
  for (const auto& [id, c] : r.claims) {
    nlohmann::ordered_json cj;
    // The verdict and the rule it was decided by; a later rule judges the quantities again.
    cj["verdict"] = nameOf(c.verdict);
    if (r.rules.count(id)) cj["rule"] = r.rules.at(id);
    cj["quantities"] = jsonQuantities(c.quantities);
    if (!c.samples.empty()) cj["per_seed"] = jsonSamples(c.samples);
    if (!c.measured.empty()) cj["measured"] = c.measured;
    claims[id] = cj;
  }
  j["claims"] = claims;
  const std::string path = pointRecordPath(recordDir, *r.point);
  fs::create_directories(fs::path(path).parent_path());  // a confirmation's folder is confirm/<point>
  writeFileAtomic(path, jsonFileText(j));
}

std::optional<PointRecord> readPointRecord(const std::string& recordDir, const SensitivityPoint& point,
                                           std::string& why) {
  const std::string path = pointRecordPath(recordDir, point);
  why.clear();
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const auto bad = [&](const std::string& what) {
    return std::runtime_error(path + ": expected a point record of `sawtooth sensitivity`, found " + what +
                              " (delete the file to run the point again)");
  };
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) > (1u << 20)) throw bad("no regular file under 1 MB");
  PointRecord rec;
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(readFileOrEmpty(path));
    const nlohmann::json& j = json;
    const std::string format = j.at("format").get<std::string>();
    if (format == kFormat1)
      throw bad("a record of format 1, which keeps its numbers in text only (convert it with "
                "docs/sensitivity/records_format2.py)");
    if (format != kFormat && format != kFormat2) throw bad("format '" + format + "'");
    rec.folder = j.at("point").get<std::string>();
    rec.key = j.at("key").get<std::string>();
    rec.runs = j.at("runs").get<int>();
    rec.commits = j.at("run_commits").get<std::map<std::string, int>>();
    rec.runSeconds = j.value("run_seconds", 0.0);
    for (const auto& [id, cj] : j.at("claims").items()) {
      PointClaim c;
      for (const auto& [name, q] : cj.at("quantities").items()) c.quantities.emplace_back(name, quantityFromJson(q));
      if (cj.contains("per_seed"))
        for (const auto& [name, v] : cj.at("per_seed").items()) {
          std::vector<double> values;
          for (const auto& x : v) values.push_back(x.is_null() ? kNotANumber : x.get<double>());
          c.samples.emplace_back(name, values);
        }
      c.measured = cj.value("measured", std::string());
      if (cj.contains("verdict")) {
        const std::string word = cj.at("verdict").get<std::string>();
        c.recordedVerdict = parse<Verdict>(word);
        if (!c.recordedVerdict) throw bad("the verdict '" + word + "' (expected " + wordList(wordsOf<Verdict>()) + ")");
      }
      c.recordedRule = cj.value("rule", std::string());
      if (!c.recordedRule.empty()) rec.rules[id] = c.recordedRule;
      rec.claims[id] = c;
    }
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("a damaged file: ") + e.what());
  }
  if (rec.folder != point.folder) throw bad("the record of point '" + rec.folder + "'");
  if (rec.key != pointKey(point)) {
    // Another program version plans the point's runs with other scene hashes; the same runs still count.
    std::vector<std::string> added;
    const std::string differs = recordedRunsDiffer(json, point, added);
    if (!differs.empty()) {
      why = "stale record " + path + " (its runs differ from this plan's: " + differs + "): the point runs again";
      return std::nullopt;
    }
    std::string list;
    for (const std::string& a : added) list += (list.empty() ? "" : ", ") + a;
    why = "record " + path + " kept: the same runs" + (list.empty() ? std::string() : "; keys added since, at their defaults: " + list);
  }
  return rec;
}

PointResult resultFromRecord(const SensitivityPoint& point, const PointRecord& record, const SensitivityPlan& plan) {
  PointResult r;
  r.point = &point;
  r.runsDone = r.runsTotal = record.runs;
  for (const auto& [id, recorded] : record.claims) {
    const PaperClaim* claim = plan.claimsFile.find(id);
    if (!claim) continue;  // a claim the plan no longer has
    PointClaim c = judgePointClaim(*claim, recorded.quantities, recorded.measured);
    c.samples = recorded.samples;
    c.recordedVerdict = recorded.recordedVerdict;
    c.recordedRule = recorded.recordedRule;
    r.claims[id] = c;
    r.rules[id] = ruleText(*claim);
  }
  r.commits = record.commits;
  r.runSeconds = record.runSeconds;
  r.fromRecord = true;
  return r;
}

}  // namespace saw
