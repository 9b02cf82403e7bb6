#include "app/studies/validate_records.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "app/report/json_table.h"
#include "app/run/json_file.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

nlohmann::ordered_json impactJson(const ImpactResult& r) {
  return {{"restitution", jsonNumberOrNull(r.restitution)}, {"tangential", jsonNumberOrNull(r.tangential)},
          {"spin", jsonNumberOrNull(r.spin)}, {"rebound_deg", jsonNumberOrNull(r.reboundDeg)}, {"error", r.error}};
}

nlohmann::ordered_json rollingJson(const RollingResult& r) {
  return {{"stop_time_s", jsonNumberOrNull(r.stopTime)}, {"stop_distance_m", jsonNumberOrNull(r.stopDistance)},
          {"rock_back_m", jsonNumberOrNull(r.rockBack)}, {"error", r.error}};
}

nlohmann::ordered_json runJson(const RunValues& v) {
  return {{"status", v.status}, {"q_mean", jsonNumberOrNull(v.q)}, {"dx_cm_mean_m", jsonNumberOrNull(v.dx)},
          {"bed_mean_height_m", jsonNumberOrNull(v.yMean)}, {"bed_top_p95_m", jsonNumberOrNull(v.top)},
          {"run_seconds", jsonNumberOrNull(v.seconds)}, {"commit", v.commit}};
}

// Readers: a member of the wrong type names the file and the member.
struct Reader {
  std::string path;
  const nlohmann::json& at(const nlohmann::json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key))
      throw std::runtime_error(path + ": " + where + " has no member '" + key + "'");
    return j.at(key);
  }
  double number(const nlohmann::json& j, const std::string& key, const std::string& where) const {
    const nlohmann::json& v = at(j, key, where);
    if (v.is_null()) return NAN;
    if (!v.is_number()) throw std::runtime_error(path + ": " + where + "." + key + " is not a number or null");
    return v.get<double>();
  }
  std::string text(const nlohmann::json& j, const std::string& key, const std::string& where) const {
    const nlohmann::json& v = at(j, key, where);
    if (!v.is_string()) throw std::runtime_error(path + ": " + where + "." + key + " is not a string");
    return v.get<std::string>();
  }
  ImpactResult impact(const nlohmann::json& j, const std::string& where) const {
    return {number(j, "restitution", where), number(j, "tangential", where), number(j, "spin", where),
            number(j, "rebound_deg", where), text(j, "error", where)};
  }
  RollingResult rolling(const nlohmann::json& j, const std::string& where) const {
    return {number(j, "stop_time_s", where), number(j, "stop_distance_m", where), number(j, "rock_back_m", where),
            text(j, "error", where)};
  }
  RunValues run(const nlohmann::json& j, const std::string& where) const {
    RunValues v;
    v.status = text(j, "status", where);
    v.q = number(j, "q_mean", where);
    v.dx = number(j, "dx_cm_mean_m", where);
    v.yMean = number(j, "bed_mean_height_m", where);
    v.top = number(j, "bed_top_p95_m", where);
    v.seconds = number(j, "run_seconds", where);
    v.commit = text(j, "commit", where);
    return v;
  }
};

}  // namespace

std::string validationRecordsPath(const std::string& reportPath) {
  return (fs::path(reportPath).parent_path() / "validation" / "records" / "validation.json").string();
}

nlohmann::ordered_json validationRecords(const ValidationData& d) {
  nlohmann::ordered_json j;
  j["format"] = kValidationRecordsFormat;
  j["scene"] = d.scenePath;
  j["duration_s"] = d.duration;
  j["seeds"] = d.seeds;
  j["cell_length_m"] = d.cellLength;
  j["diameter_m"] = d.diameter;
  j["impact_note"] = d.impactNote;
  nlohmann::ordered_json impacts = nlohmann::ordered_json::array();
  for (const ImpactRow& r : d.impacts)
    impacts.push_back({{"label", r.c.label}, {"a", r.c.a}, {"b", r.c.b}, {"speed", r.c.speed},
                       {"angle_deg", r.c.angleDeg}, {"mu", r.mu}, {"table_e", r.tableE},
                       {"sawtooth", impactJson(r.sawtooth)}, {"liggghts", impactJson(r.liggghts)},
                       {"kondic", impactJson(r.kondic)}});
  j["impacts"] = impacts;
  const RollingRow& w = d.rolling;
  j["rolling"] = {{"species", w.c.species}, {"speed", w.c.speed}, {"x0", w.c.x0}, {"rolling_friction", w.muR},
                  {"analytic_stop_m", jsonNumberOrNull(w.analyticStop)}, {"note", d.rollingNote},
                  {"sawtooth", rollingJson(w.sawtooth)}, {"liggghts", rollingJson(w.liggghts)},
                  {"cdt", rollingJson(w.cdt)}};
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const UnitResult& u : d.units)
    runs.push_back({{"case", u.unit->vcase->name}, {"seed", u.unit->seed}, {"sawtooth", runJson(u.sawtooth)},
                    {"liggghts", runJson(u.liggghts)}, {"paper", runJson(u.paper)}});
  j["runs"] = runs;
  return j;
}

void readValidationRecords(const std::string& path, ValidationData& d, std::vector<ValidationUnit>& units) {
  const nlohmann::json j = readJsonFileOrNull(path);
  if (!j.is_object()) throw std::runtime_error(path + ": not found or not a JSON object (the records of a validation)");
  const Reader r{path};
  if (r.number(j, "format", "the records") != kValidationRecordsFormat)
    throw std::runtime_error(path + ": format " + j["format"].dump() + ", expected " +
                             std::to_string(kValidationRecordsFormat));
  d.duration = r.number(j, "duration_s", "the records");
  d.seeds = static_cast<int>(r.number(j, "seeds", "the records"));
  d.cellLength = r.number(j, "cell_length_m", "the records");
  d.diameter = r.number(j, "diameter_m", "the records");
  d.impactNote = r.text(j, "impact_note", "the records");
  d.impacts.clear();
  for (const nlohmann::json& i : r.at(j, "impacts", "the records")) {
    ImpactRow row;
    const std::string where = "impacts[" + std::to_string(d.impacts.size()) + "]";
    row.c = {r.text(i, "label", where), static_cast<int>(r.number(i, "a", where)), static_cast<int>(r.number(i, "b", where)),
             r.number(i, "speed", where), r.number(i, "angle_deg", where)};
    row.mu = r.number(i, "mu", where);
    row.tableE = r.number(i, "table_e", where);
    row.sawtooth = r.impact(r.at(i, "sawtooth", where), where + ".sawtooth");
    row.liggghts = r.impact(r.at(i, "liggghts", where), where + ".liggghts");
    row.kondic = r.impact(r.at(i, "kondic", where), where + ".kondic");
    d.impacts.push_back(row);
  }
  const nlohmann::json& w = r.at(j, "rolling", "the records");
  d.rolling.c = {static_cast<int>(r.number(w, "species", "rolling")), r.number(w, "speed", "rolling"),
                 r.number(w, "x0", "rolling")};
  d.rolling.muR = r.number(w, "rolling_friction", "rolling");
  d.rolling.analyticStop = r.number(w, "analytic_stop_m", "rolling");
  d.rollingNote = r.text(w, "note", "rolling");
  d.rolling.sawtooth = r.rolling(r.at(w, "sawtooth", "rolling"), "rolling.sawtooth");
  d.rolling.liggghts = r.rolling(r.at(w, "liggghts", "rolling"), "rolling.liggghts");
  d.rolling.cdt = r.rolling(r.at(w, "cdt", "rolling"), "rolling.cdt");
  d.cases = validationCases(d.duration);
  units = validationUnits(d.cases, d.seeds, "records", {});
  d.units.clear();
  for (const nlohmann::json& u : r.at(j, "runs", "the records")) {
    const std::string where = "runs[" + std::to_string(d.units.size()) + "]";
    const std::string name = r.text(u, "case", where);
    const int seed = static_cast<int>(r.number(u, "seed", where));
    const auto it = std::find_if(units.begin(), units.end(),
                                 [&](const ValidationUnit& v) { return v.vcase->name == name && v.seed == seed; });
    if (it == units.end())
      throw std::runtime_error(path + ": " + where + " is case '" + name + "' seed " + std::to_string(seed) +
                               ", not a case of a " + std::to_string(d.seeds) + "-seed study of this duration");
    UnitResult ur;
    ur.unit = &*it;
    ur.sawtooth = r.run(r.at(u, "sawtooth", where), where + ".sawtooth");
    ur.liggghts = r.run(r.at(u, "liggghts", where), where + ".liggghts");
    ur.paper = r.run(r.at(u, "paper", where), where + ".paper");
    d.units.push_back(ur);
  }
}

}  // namespace saw
