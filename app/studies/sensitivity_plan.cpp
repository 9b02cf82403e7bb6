#include "app/studies/sensitivity_plan.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "app/scene/claims_reader.h"
#include "app/scene/scene_input.h"
#include "app/studies/figures_plan.h"

namespace saw {
namespace {

// The file name and the plan's error messages: file:line:column, key, expected, found.
struct PlanReader {
  std::string file;
  bool quick = false;  // --quick: a value's quick: overrides replace its set:
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& expected,
                         const std::string& found) const {
    const YAML::Mark m = n.Mark();
    throw SceneError(file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, key, expected, found);
  }
  std::string found(const YAML::Node& n) const {
    if (!n || n.IsNull()) return "nothing";
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    return n.IsMap() ? "a map" : "a list";
  }
  std::string scalar(const YAML::Node& n, const std::string& key, const std::string& expected) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, expected, found(n));
    return n.Scalar();
  }
  void keysOf(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed) const {
    if (!n.IsMap()) fail(n, key, "a map", found(n));
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    for (auto it = n.begin(); it != n.end(); ++it)
      if (!allowed.count(it->first.Scalar()))
        fail(it->first, key.empty() ? it->first.Scalar() : key + "." + it->first.Scalar(), "one of " + list,
             "'" + it->first.Scalar() + "'");
  }
  std::vector<std::string> overrides(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, key, "a list of 'key.path=value' overrides", found(n));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string s = scalar(n[i], key + "[" + std::to_string(i) + "]", "a 'key.path=value' override");
      if (s.find('=') == std::string::npos || s.front() == '=')
        fail(n[i], key + "[" + std::to_string(i) + "]", "a 'key.path=value' override", "'" + s + "'");
      out.push_back(s);
    }
    return out;
  }
};

bool plainName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::set<std::string> figureStems() {
  std::set<std::string> stems;
  for (const std::string& f : figureNames())
    for (const std::string& s : figureScenes(f)) stems.insert(s);
  return stems;
}

SensitivityScene readScene(const PlanReader& r, const YAML::Node& n, const std::string& key) {
  r.keysOf(n, key, {"seeds", "duration", "average_from", "vary"});
  SensitivityScene s;
  if (n["seeds"]) {
    const std::string t = r.scalar(n["seeds"], key + ".seeds", "a seed count from 1 to 100");
    std::size_t used = 0;
    int v = 0;
    try { v = std::stoi(t, &used); } catch (const std::exception&) { used = 0; }
    if (used != t.size() || v < 1 || v > 100) r.fail(n["seeds"], key + ".seeds", "a seed count from 1 to 100", "'" + t + "'");
    s.seeds = v;
  }
  if (n["duration"]) s.duration = r.scalar(n["duration"], key + ".duration", "a time such as '60 s'");
  if (n["average_from"]) s.averageFrom = r.scalar(n["average_from"], key + ".average_from", "a time such as '30 s'");
  if (n["vary"]) {
    if (!n["vary"].IsMap()) r.fail(n["vary"], key + ".vary", "a sweep vary map", r.found(n["vary"]));
    YAML::Emitter e;
    e << n["vary"];
    s.varyYaml = e.c_str();
  }
  return s;
}

SensitivitySetting readSetting(const PlanReader& r, const YAML::Node& n, const std::string& key) {
  r.keysOf(n, key, {"set", "scenes"});
  SensitivitySetting s;
  if (n["set"]) s.sets = r.overrides(n["set"], key + ".set");
  if (n["scenes"]) {
    const std::set<std::string> stems = figureStems();
    r.keysOf(n["scenes"], key + ".scenes", stems);
    for (auto it = n["scenes"].begin(); it != n["scenes"].end(); ++it)
      s.scenes[it->first.Scalar()] = readScene(r, it->second, key + ".scenes." + it->first.Scalar());
  }
  return s;
}

void readClaims(const PlanReader& r, const YAML::Node& n, SensitivityPlan& p) {
  if (!n.IsMap() || n.size() == 0) r.fail(n, "claims", "a map of claim id to the figures its runs need", r.found(n));
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string id = it->first.Scalar(), key = "claims." + id;
    const PaperClaim* info = p.claimsFile.find(id);
    if (!info) {
      std::string ids;
      for (const std::string& c : p.claimsFile.ids()) ids += (ids.empty() ? "" : ", ") + c;
      r.fail(it->first, key, "a claim of " + p.claimsFile.path + " (" + ids + ")", "'" + id + "'");
    }
    if (!it->second.IsSequence() || it->second.size() == 0) r.fail(it->second, key, "a list of figures (fig2 ... fig8)", r.found(it->second));
    std::vector<std::string> figs;
    // A copy: it->second lives in a proxy that dies with the expression, not with the loop.
    const YAML::Node figureList = it->second;
    for (const YAML::Node& f : figureList) {
      const std::string name = r.scalar(f, key, "a figure name (fig2 ... fig8)");
      try {
        for (const std::string& g : parseFigureList(name)) figs.push_back(g);
      } catch (const std::invalid_argument&) {
        r.fail(f, key, "a figure name (fig2 ... fig8)", "'" + name + "'");
      }
    }
    std::vector<std::string> need;
    for (const std::string& g : info->figures)
      for (const std::string& stem : figureScenes(g)) need.push_back(stem);
    const std::vector<std::string> have = [&] {
      std::vector<std::string> s;
      for (const std::string& g : figs)
        for (const std::string& stem : figureScenes(g)) s.push_back(stem);
      return s;
    }();
    for (const std::string& stem : need)
      if (std::find(have.begin(), have.end(), stem) == have.end())
        r.fail(it->second, key, std::string("figures whose runs include ") + stem + " (" + p.claimsFile.path + " names " +
               info->figures.front() + (info->figures.size() > 1 ? " and more" : "") + ")",
               r.found(it->second));
    p.claims.push_back(id);
    p.claimFigures[id] = figs;
  }
}

SensitivityValue readValue(const PlanReader& r, const YAML::Node& v, const std::string& key,
                           const std::vector<std::string>& keys, const std::string& baseline) {
  SensitivityValue out;
  if (v.IsMap()) {
    r.keysOf(v, key, {"value", "set", "quick"});
    if (!v["value"]) r.fail(v, key + ".value", "the value's label", "nothing");
    out.label = r.scalar(v["value"], key + ".value", "the value's label");
    if (v["set"]) out.sets = r.overrides(v["set"], key + ".set");
    // quick: the overrides of a --quick smoke run, for a value whose own (a 30 s run) would dwarf it.
    if (v["quick"]) {
      if (!v["set"]) r.fail(v["quick"], key + ".quick", "quick: beside a set: (it replaces that set: under --quick)", "no set:");
      const std::vector<std::string> q = r.overrides(v["quick"], key + ".quick");
      if (r.quick) out.sets = q;
    }
    return out;
  }
  out.label = r.scalar(v, key, "a value, or a map {value: LABEL, set: [key=value, ...]}");
  if (keys.empty()) r.fail(v, key, "a map {value: LABEL, set: [...]} (the parameter has no keys:)", "'" + out.label + "'");
  if (out.label != baseline)
    for (const std::string& k : keys) out.sets.push_back(k + "=" + out.label);
  return out;
}

SensitivityParameter readParameter(const PlanReader& r, const std::string& name, const YAML::Node& n) {
  const std::string key = "parameters." + name;
  r.keysOf(n, key, {"reason", "keys", "baseline", "values", "figures", "cross"});
  SensitivityParameter p;
  p.name = name;
  p.line = n.Mark().line + 1;
  if (!n["reason"]) r.fail(n, key + ".reason", "a one-line physical reason for the range", "nothing");
  p.reason = r.scalar(n["reason"], key + ".reason", "a one-line physical reason for the range");
  std::vector<std::string> keys;
  if (n["keys"]) {
    if (!n["keys"].IsSequence() || n["keys"].size() == 0) r.fail(n["keys"], key + ".keys", "a list of key paths", r.found(n["keys"]));
    for (const YAML::Node& k : n["keys"]) keys.push_back(r.scalar(k, key + ".keys", "a key path"));
  }
  const std::string baseline = n["baseline"] ? r.scalar(n["baseline"], key + ".baseline", "the baseline value") : "";
  if (!keys.empty() && baseline.empty()) r.fail(n, key + ".baseline", "the value that paper_common uses (with keys:)", "nothing");
  const YAML::Node vs = n["values"];
  if (!vs || !vs.IsSequence() || vs.size() < 2) r.fail(vs ? vs : n, key + ".values", "a list of at least two values", r.found(vs));
  std::set<std::string> labels;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    SensitivityValue v = readValue(r, vs[i], key + ".values[" + std::to_string(i) + "]", keys, baseline);
    if (!labels.insert(v.label).second) r.fail(vs[i], key + ".values[" + std::to_string(i) + "]", "a value not listed before", "'" + v.label + "' again");
    p.values.push_back(std::move(v));
  }
  if (const YAML::Node fs = n["figures"]) {
    const std::string expected = "a list of figure names (fig2 ... fig8)";
    if (!fs.IsSequence() || fs.size() == 0) r.fail(fs, key + ".figures", expected, r.found(fs));
    for (const YAML::Node& f : fs) {
      const std::string name = r.scalar(f, key + ".figures", expected);
      try {
        for (const std::string& g : parseFigureList(name)) p.figures.push_back(g);
      } catch (const std::invalid_argument&) {
        r.fail(f, key + ".figures", expected, "'" + name + "'");
      }
    }
  }
  if (const YAML::Node c = n["cross"]) {
    const std::string t = r.scalar(c, key + ".cross", "true or false");
    if (t != "true" && t != "false") r.fail(c, key + ".cross", "true or false", "'" + t + "'");
    p.autoCross = t == "true";
  }
  const long bases = std::count_if(p.values.begin(), p.values.end(), [](const SensitivityValue& v) { return v.baseline(); });
  if (bases != 1)
    r.fail(vs, key + ".values", "exactly one baseline value (no set:, or the baseline: value)", std::to_string(bases));
  return p;
}

void readCrosses(const PlanReader& r, const YAML::Node& n, SensitivityPlan& p) {
  if (n.IsMap()) {
    r.keysOf(n, "cross", {"auto"});
    const std::string expected = "the number of parameters to cross, 2 to 4";
    if (!n["auto"]) r.fail(n, "cross.auto", expected, "nothing");
    const std::string t = r.scalar(n["auto"], "cross.auto", expected);
    if (t != "2" && t != "3" && t != "4") r.fail(n["auto"], "cross.auto", expected, "'" + t + "'");
    p.autoCross = t[0] - '0';
    return;
  }
  if (!n.IsSequence()) r.fail(n, "cross", "a list of parameter pairs [a, b], or {auto: N}", r.found(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = "cross[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) r.fail(n[i], key, "a pair [a, b] of parameter names", r.found(n[i]));
    std::string ab[2];
    for (int j = 0; j < 2; ++j) {
      ab[j] = r.scalar(n[i][j], key, "a parameter name");
      const bool known = std::any_of(p.parameters.begin(), p.parameters.end(), [&](const SensitivityParameter& q) { return q.name == ab[j]; });
      if (!known) r.fail(n[i][j], key, "a parameter listed under parameters:", "'" + ab[j] + "'");
    }
    if (ab[0] == ab[1]) r.fail(n[i], key, "two different parameters", "'" + ab[0] + "' twice");
    p.crosses.emplace_back(ab[0], ab[1]);
  }
}

}  // namespace

SensitivityPlan readSensitivityPlan(const std::string& path, bool quick) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, 0, "", "a readable sensitivity plan file", "no such file");
  std::ostringstream s;
  s << in.rdbuf();
  return readSensitivityPlanFromString(s.str(), path, quick);
}

SensitivityPlan readSensitivityPlanFromString(const std::string& text, const std::string& displayName, bool quick) {
  const PlanReader r{displayName, quick};
  YAML::Node root = loadYamlDocument(text, displayName);
  r.keysOf(root, "", {"name", "setting_note", "setting", "quick", "claims", "parameters", "cross", "confirm"});
  SensitivityPlan p;
  p.path = displayName;
  p.claimsFile = readClaimsFile(defaultClaimsPath());
  if (root["setting_note"]) p.settingNote = r.scalar(root["setting_note"], "setting_note", "one line");
  if (!root["setting"]) r.fail(root, "setting", "a setting: map {set: [...], scenes: {...}}", "nothing");
  p.setting = readSetting(r, root["setting"], "setting");
  if (quick) {
    if (!root["quick"]) r.fail(root, "quick", "a quick: setting for --quick", "nothing");
    p.setting = readSetting(r, root["quick"], "quick");
  }
  if (!root["claims"]) r.fail(root, "claims", "a map of claim id to figures", "nothing");
  readClaims(r, root["claims"], p);
  const YAML::Node ps = root["parameters"];
  if (!ps || !ps.IsMap() || ps.size() == 0) r.fail(ps ? ps : root, "parameters", "a map of parameters", r.found(ps));
  for (auto it = ps.begin(); it != ps.end(); ++it) {
    const std::string name = it->first.Scalar();
    if (!plainName(name)) r.fail(it->first, "parameters." + name, "a name of letters, digits and '_'", "'" + name + "'");
    p.parameters.push_back(readParameter(r, name, it->second));
  }
  if (root["cross"]) readCrosses(r, root["cross"], p);
  if (const YAML::Node c = root["confirm"]) {
    if (!c.IsMap()) r.fail(c, "confirm", "a map {set: [...]}", r.found(c));
    r.keysOf(c, "confirm", {"set"});
    p.confirm = true;
    p.confirmSets = quick ? p.setting.sets : (c["set"] ? r.overrides(c["set"], "confirm.set") : std::vector<std::string>{});
  }
  return p;
}

}  // namespace saw
