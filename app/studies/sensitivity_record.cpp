#include "app/studies/sensitivity_record.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "sim/hash.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

constexpr const char* kFormat = "sawtooth sensitivity point record 1";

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
  nlohmann::ordered_json claims = nlohmann::ordered_json::object();
  for (const auto& [id, c] : r.claims) {
    nlohmann::ordered_json cj;
    cj["verdict"] = c.verdict;
    // JSON has no NaN: an unknown standard error is left out, and read back as NaN.
    if (c.stat.ok && std::isfinite(c.stat.value)) {
      // Which statistic: a record of another one (the tables' choice changed) keeps its verdict only.
      if (const SensitivityClaimInfo* info = findSensitivityClaim(id)) cj["statistic_of"] = info->label;
      cj["statistic"] = c.stat.value;
      if (std::isfinite(c.stat.se)) cj["se"] = c.stat.se;
    }
    if (!c.measured.empty()) cj["measured"] = c.measured;
    if (r.rules.count(id)) cj["rule"] = r.rules.at(id);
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
  try {
    const nlohmann::json j = nlohmann::json::parse(readFileOrEmpty(path));
    if (j.at("format").get<std::string>() != kFormat) throw bad("format '" + j.at("format").get<std::string>() + "'");
    rec.folder = j.at("point").get<std::string>();
    rec.key = j.at("key").get<std::string>();
    rec.runs = j.at("runs").get<int>();
    rec.commits = j.at("run_commits").get<std::map<std::string, int>>();
    rec.runSeconds = j.value("run_seconds", 0.0);
    for (const auto& [id, cj] : j.at("claims").items()) {
      PointClaim c;
      c.verdict = cj.at("verdict").get<std::string>();
      const SensitivityClaimInfo* info = findSensitivityClaim(id);
      const bool sameStatistic = info && cj.value("statistic_of", std::string()) == info->label;
      if (cj.contains("statistic") && sameStatistic) {
        c.stat.ok = true;
        c.stat.value = cj.at("statistic").get<double>();
        c.stat.se = cj.contains("se") && !cj.at("se").is_null() ? cj.at("se").get<double>() : std::nan("");
      }
      if (sameStatistic) c.measured = cj.value("measured", std::string());
      if (cj.contains("rule")) rec.rules[id] = cj.at("rule").get<std::string>();
      rec.claims[id] = c;
    }
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("a damaged file: ") + e.what());
  }
  if (rec.folder != point.folder) throw bad("the record of point '" + rec.folder + "'");
  if (rec.key != pointKey(point)) {
    why = "stale record " + path + " (its runs' scenes differ from this plan's): the point runs again";
    return std::nullopt;
  }
  return rec;
}

PointResult resultFromRecord(const SensitivityPoint& point, const PointRecord& record) {
  PointResult r;
  r.point = &point;
  r.runsDone = r.runsTotal = record.runs;
  r.claims = record.claims;
  r.rules = record.rules;
  r.commits = record.commits;
  r.runSeconds = record.runSeconds;
  r.fromRecord = true;
  return r;
}

}  // namespace saw
