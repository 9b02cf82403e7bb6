#include "app/tools/regress_manifest.h"

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/run/json_file.h"
#include "app/run/provenance.h"

namespace saw {
namespace {

constexpr const char* kFormat = "sawtooth-regress-baseline 1";

nlohmann::ordered_json caseJson(const ManifestCase& c) {
  nlohmann::ordered_json j;
  j["name"] = c.name;
  j["scene"] = c.scene;
  j["set"] = c.sets;
  j["snapshots"] = c.snapshots;
  j["threads"] = c.threads;
  j["scene_hash"] = c.sceneHash;
  j["state_hash"] = c.stateHash;
  j["images"] = c.images;
  j["series"] = "series.csv";
  j["exit_code"] = c.exitCode;
  j["wall_time_s"] = c.wallSeconds;
  return j;
}

std::vector<std::string> stringList(const nlohmann::json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_array())
    throw std::runtime_error(where + "." + key + ": expected a list of strings");
  std::vector<std::string> out;
  for (const auto& e : j[key]) {
    if (!e.is_string()) throw std::runtime_error(where + "." + key + ": expected a list of strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

std::string requiredString(const nlohmann::json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_string()) throw std::runtime_error(where + "." + key + ": expected a string");
  return j[key].get<std::string>();
}

ManifestCase readCase(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + ": expected an object");
  ManifestCase c;
  c.name = requiredString(j, "name", where);
  c.scene = requiredString(j, "scene", where);
  c.sets = stringList(j, "set", where);
  c.snapshots = stringList(j, "snapshots", where);
  c.images = stringList(j, "images", where);
  c.sceneHash = requiredString(j, "scene_hash", where);
  c.stateHash = requiredString(j, "state_hash", where);
  if (!j.contains("threads") || !j["threads"].is_number_integer())
    throw std::runtime_error(where + ".threads: expected an integer");
  c.threads = j["threads"].get<int>();
  c.exitCode = j.value("exit_code", 0);
  c.wallSeconds = j.value("wall_time_s", 0.0);
  return c;
}

}  // namespace

BuildIdentity thisBuild() { return {SAWTOOTH_VERSION, buildCommitLabel(), compilerVersion(), buildFlags()}; }

const ManifestCase* RegressManifest::find(const std::string& name) const {
  for (const ManifestCase& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

std::string manifestJson(const RegressManifest& m) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["suite"] = m.suite;
  j["suite_file"] = m.suiteFile;
  j["program"] = {{"version", m.build.version}, {"commit", m.build.commit}, {"compiler", m.build.compiler},
                  {"flags", m.build.flags}};
  j["machine"] = {{"cpu", m.cpu}, {"cores", m.cores}};
  j["recorded_at"] = m.recordedAt;
  j["cases"] = nlohmann::ordered_json::array();
  for (const ManifestCase& c : m.cases) j["cases"].push_back(caseJson(c));
  return jsonFileText(j);
}

RegressManifest readManifest(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": no baseline manifest; record one with `sawtooth regress record SUITE.yaml "
                             "--baseline DIR`");
  const nlohmann::json j = readJsonFileOrNull(path);
  if (!j.is_object()) throw std::runtime_error(path + ": expected a JSON object (a baseline manifest), found " +
                                               (j.is_null() ? std::string("no JSON") : std::string(j.type_name())));
  if (jsonString(j, {"format"}) != kFormat)
    throw std::runtime_error(path + ": format: expected '" + kFormat + "', found '" + jsonString(j, {"format"}) + "'");
  RegressManifest m;
  m.suite = jsonString(j, {"suite"});
  m.suiteFile = jsonString(j, {"suite_file"});
  m.build = {jsonString(j, {"program", "version"}), jsonString(j, {"program", "commit"}),
             jsonString(j, {"program", "compiler"}), jsonString(j, {"program", "flags"})};
  m.cpu = jsonString(j, {"machine", "cpu"});
  m.recordedAt = jsonString(j, {"recorded_at"});
  if (!j.contains("cases") || !j["cases"].is_array()) throw std::runtime_error(path + ": cases: expected a list");
  for (std::size_t i = 0; i < j["cases"].size(); ++i)
    m.cases.push_back(readCase(j["cases"][i], path + ": cases[" + std::to_string(i) + "]"));
  return m;
}

std::vector<std::string> staleReasons(const RegressManifest& b, const BuildIdentity& now,
                                      const std::vector<CaseThreads>& cases) {
  std::vector<std::string> why;
  if (b.build.compiler != now.compiler)
    why.push_back("recorded by " + b.build.compiler + ", this build is " + now.compiler);
  if (b.build.flags != now.flags)
    why.push_back("recorded with flags '" + b.build.flags + "', this build has '" + now.flags + "'");
  for (const CaseThreads& c : cases) {
    const ManifestCase* m = b.find(c.name);
    if (m && m->threads != c.threads)
      why.push_back("case " + c.name + " was recorded with solver.threads = " + std::to_string(m->threads) +
                    ", the suite now gives " + std::to_string(c.threads));
  }
  return why;
}

}  // namespace saw
