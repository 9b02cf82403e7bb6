#include "app/studies/sweep_records.h"

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/cli/usage_error.h"
#include "app/report/json_table.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/scene/scene_equivalence.h"

namespace saw {
namespace {

constexpr const char* kFormat = "sawtooth-sweep-record-1";

// A number of the record: null stands for NaN (not measured), as in every JSON file the program writes.
double numberAt(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) throw std::runtime_error(std::string("'") + key + "' is not a number or null");
  return v.get<double>();
}

}  // namespace

bool recordsOfThisSweep(const std::string& recordsDir, const std::string& frozenSceneText, std::string* why) {
  const nlohmann::json recorded = readJsonFileOrNull(recordsDir + "/sweep_scene.json");
  if (!recorded.is_object()) {
    if (why) *why = "no sweep_scene.json";
    return false;
  }
  const SceneComparison c = compareRecordedScene(nlohmann::ordered_json(recorded), seriesSceneJson(frozenSceneText));
  if (why) *why = c.difference;
  return c.difference.empty();
}

void requireRecordsOfThisSweep(const std::string& recordsDir, const std::string& frozenSceneText) {
  std::error_code ec;
  if (!std::filesystem::exists(recordsDir + "/sweep_scene.json", ec)) return;
  std::string why;
  if (!recordsOfThisSweep(recordsDir, frozenSceneText, &why))
    throw UsageError("--records " + recordsDir + " holds the records of another sweep (" + why +
                     "); give each sweep its own records folder");
}

void writeRecordsScene(const std::string& recordsDir, const std::string& frozenSceneText) {
  if (recordsOfThisSweep(recordsDir, frozenSceneText)) return;
  std::filesystem::create_directories(recordsDir);
  writeFileAtomic(recordsDir + "/sweep_scene.json", jsonFileText(seriesSceneJson(frozenSceneText)));
}

std::string sweepRecordPath(const std::string& recordsDir, const std::string& folder) {
  return recordsDir + "/" + folder + ".json";
}

void writeSweepRecord(const std::string& recordsDir, const RunSummary& row, const std::string& sceneHash) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["folder"] = row.folder;
  j["axis_values"] = row.axisValues;
  j["seed"] = row.seed;
  j["scene_hash"] = sceneHash;
  j["commit"] = row.commit;
  j["status"] = row.status;
  j["q_mean"] = jsonNumberOrNull(row.qMean);
  j["q_final"] = jsonNumberOrNull(row.qFinal);
  j["dx_cm_final"] = jsonNumberOrNull(row.dxFinal);
  j["q_exit_final"] = jsonNumberOrNull(row.qExitFinal);
  j["dx_cm_mean"] = jsonNumberOrNull(row.dxMean);
  j["t90_s"] = jsonNumberOrNull(row.t90);
  j["q0"] = jsonNumberOrNull(row.q0);
  j["runtime_s"] = jsonNumberOrNull(row.runtime);
  j["cpu_s"] = jsonNumberOrNull(row.cpuSeconds);
  j["t_end_s"] = jsonNumberOrNull(row.tEnd);
  nlohmann::ordered_json bed = nlohmann::ordered_json::object();
  const std::vector<std::string>& columns = aggregatedBedColumns();
  for (std::size_t k = 0; k < columns.size() && k < row.bedMeans.size(); ++k)
    bed[columns[k] + "_mean"] = jsonNumberOrNull(row.bedMeans[k]);
  j["bed_means"] = bed;
  std::filesystem::create_directories(recordsDir);
  writeFileAtomic(sweepRecordPath(recordsDir, row.folder), jsonFileText(j));
}

std::optional<RunSummary> readSweepRecord(const std::string& recordsDir, const std::string& folder,
                                          const std::string& expectedHash, bool sameSweep, bool* stale) {
  if (stale) *stale = false;
  const std::string path = sweepRecordPath(recordsDir, folder);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const auto bad = [&](const std::string& what) {
    return std::runtime_error(path + ": not a sweep record (" + what + ")");
  };
  if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) > (1u << 20))
    throw bad("no regular file under 1 MB");
  RunSummary s;
  std::string hash;
  try {
    const nlohmann::json j = nlohmann::json::parse(readFileOrEmpty(path));
    if (j.at("format").get<std::string>() != kFormat)
      throw bad("format '" + j.at("format").get<std::string>() + "', expected '" + kFormat + "'");
    s.folder = j.at("folder").get<std::string>();
    if (s.folder != folder) throw bad("it records the run '" + s.folder + "'");
    s.axisValues = j.at("axis_values").get<std::vector<std::string>>();
    s.seed = j.at("seed").get<std::uint64_t>();
    hash = j.at("scene_hash").get<std::string>();
    s.commit = j.at("commit").get<std::string>();
    s.status = j.at("status").get<std::string>();
    s.qMean = numberAt(j, "q_mean");
    s.qFinal = numberAt(j, "q_final");
    s.dxFinal = numberAt(j, "dx_cm_final");
    s.qExitFinal = numberAt(j, "q_exit_final");
    s.dxMean = numberAt(j, "dx_cm_mean");
    s.t90 = numberAt(j, "t90_s");
    s.q0 = j.contains("q0") ? numberAt(j, "q0") : std::numeric_limits<double>::quiet_NaN();
    s.runtime = numberAt(j, "runtime_s");
    s.cpuSeconds = j.contains("cpu_s") ? numberAt(j, "cpu_s") : std::numeric_limits<double>::quiet_NaN();
    s.tEnd = numberAt(j, "t_end_s");
    const nlohmann::json& bed = j.at("bed_means");
    for (const std::string& c : aggregatedBedColumns())
      s.bedMeans.push_back(bed.contains(c + "_mean") ? numberAt(bed, (c + "_mean").c_str())
                                                     : std::numeric_limits<double>::quiet_NaN());
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("a damaged file: ") + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw bad(what);
  }
  if (!s.completed()) throw bad("status '" + s.status + "': only completed runs are recorded");
  if (!expectedHash.empty() && hash != expectedHash && !sameSweep) {
    if (stale) *stale = true;
    return std::nullopt;
  }
  return s;
}

}  // namespace saw
