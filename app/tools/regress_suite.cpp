#include "app/tools/regress_suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "app/scene/nearest_word.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_input.h"
#include "app/scene/scene_reader.h"
#include "app/scene/units.h"
#include "render/series_table.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

std::string nodeText(const YAML::Node& n) {
  if (!n) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

// Where an error is: the suite file, and the node's position.
struct Ctx {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& expected,
                         const std::string& found, const std::string& note = {}) const {
    const bool placed = at && at.Mark().line >= 0;
    throw SceneError(file, placed ? at.Mark().line + 1 : 0, placed ? at.Mark().column + 1 : 0, key, expected, found,
                     note);
  }
  // A key outside the allowed set, with the nearest allowed word.
  [[noreturn]] void unknown(const YAML::Node& keyNode, const std::string& path,
                            const std::vector<std::string>& allowed) const {
    std::string list;
    for (std::size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + allowed[i];
    const std::string near = nearestWord(keyNode.Scalar(), allowed);
    fail(keyNode, path, "one of " + list, "'" + keyNode.Scalar() + "'",
         near.empty() ? std::string() : "did you mean '" + near + "'?");
  }
};

std::vector<std::string> parseSetList(const Ctx& c, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) c.fail(n, key, "a list of 'key.path=value' overrides", nodeText(n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node s = n[i];
    if (!s.IsScalar() || s.Scalar().find('=') == std::string::npos)
      c.fail(s, key + "[" + std::to_string(i) + "]", "an override 'key.path=value'", nodeText(s));
    out.push_back(s.Scalar());
  }
  return out;
}

std::vector<std::string> parseSnapshots(const Ctx& c, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) c.fail(n, key, "a non-empty list of times (e.g. [0, 0.5 s, end])", nodeText(n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node t = n[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!t.IsScalar()) c.fail(t, k, "a time >= 0 or 'end'", nodeText(t));
    if (t.Scalar() != "end") {
      try {
        if (!(parseQuantity(t.Scalar(), Quantity::Time) >= 0)) c.fail(t, k, "a time >= 0 or 'end'", nodeText(t));
      } catch (const QuantityError& e) {
        c.fail(t, k, "a time >= 0 or 'end'", nodeText(t), e.detail());
      }
    }
    out.push_back(t.Scalar());
  }
  return out;
}

double parseNumber(const Ctx& c, const YAML::Node& n, const std::string& key, double lo, double hi,
                   const std::string& expected, bool whole = false) {
  if (!n.IsScalar()) c.fail(n, key, expected, nodeText(n));
  double v = NAN;
  try {
    v = parseQuantity(n.Scalar(), Quantity::Dimensionless);
  } catch (const QuantityError&) {
    c.fail(n, key, expected, nodeText(n));
  }
  if (!(v >= lo && v <= hi) || (whole && v != std::floor(v))) c.fail(n, key, expected, nodeText(n));
  return v;
}

void parseImageTolerance(const Ctx& c, const YAML::Node& n, const std::string& key, RegressTolerances& t) {
  if (!n.IsMap()) c.fail(n, key, "a map (bad_pixels, threshold)", nodeText(n));
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    const char* pixels = "a whole number of pixels in [0, 1e9]";
    const char* channel = "a whole channel difference in [0, 255]";
    if (k == "bad_pixels")
      t.badPixels = static_cast<std::int64_t>(parseNumber(c, it->second, key + "." + k, 0, 1e9, pixels, true));
    else if (k == "threshold")
      t.threshold = static_cast<int>(parseNumber(c, it->second, key + "." + k, 0, 255, channel, true));
    else
      c.unknown(it->first, key + "." + k, {"bad_pixels", "threshold"});
  }
}

std::vector<std::string> seriesColumnNames() {
  std::vector<std::string> names;
  for (const SeriesColumn& col : seriesColumns()) names.emplace_back(col.name);
  return names;
}

void parseSeriesTolerance(const Ctx& c, const YAML::Node& n, const std::string& key, RegressTolerances& t) {
  if (!n.IsMap()) c.fail(n, key, "a map from series.csv column to its largest allowed deviation", nodeText(n));
  const std::vector<std::string> names = seriesColumnNames();
  t.series.clear();
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string col = it->first.Scalar();
    if (col == "t" || std::find(names.begin(), names.end(), col) == names.end()) {
      std::vector<std::string> allowed(names.begin() + 1, names.end());
      c.unknown(it->first, key + "." + col, allowed);
    }
    t.series.emplace_back(col, parseNumber(c, it->second, key + "." + col, 0, 1e300, "a deviation >= 0"));
  }
}

// tolerances: replaces the given entries of t (a case's block overrides the suite's, key by key).
void parseTolerances(const Ctx& c, const YAML::Node& n, const std::string& key, RegressTolerances& t) {
  if (!n.IsMap()) c.fail(n, key, "a map (image, series, state_hash)", nodeText(n));
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k == "image") {
      parseImageTolerance(c, it->second, key + "." + k, t);
    } else if (k == "series") {
      parseSeriesTolerance(c, it->second, key + "." + k, t);
    } else if (k == "state_hash") {
      const std::string v = it->second.IsScalar() ? it->second.Scalar() : "";
      if (v != "report" && v != "must_match")
        c.fail(it->second, key + "." + k, "report or must_match", nodeText(it->second));
      t.stateHashMustMatch = v == "must_match";
    } else {
      c.unknown(it->first, key + "." + k, {"image", "series", "state_hash"});
    }
  }
}

bool validCaseName(const std::string& s) {
  if (s.empty() || s.size() > 100 || s[0] == '.') return false;
  for (char ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.') return false;
  return true;
}

// The suite-level values every case starts from.
struct CaseDefaults {
  std::vector<std::string> sets, snapshots{"0", "end"};
  int setLine = 0, snapshotsLine = 0;
  RegressTolerances tolerances;
};

RegressCase parseCase(const Ctx& c, const YAML::Node& n, const std::string& key, const CaseDefaults& d) {
  if (!n.IsMap()) c.fail(n, key, "a map (name, scene, set, snapshots, tolerances)", nodeText(n));
  RegressCase rc;
  rc.line = n.Mark().line + 1;
  rc.sets = d.sets;
  rc.suiteSets = d.sets.size();
  rc.suiteSetLine = d.setLine;
  rc.snapshots = d.snapshots;
  rc.snapshotsLine = d.snapshotsLine;
  rc.tolerances = d.tolerances;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar(), path = key + "." + k;
    if (k == "name") {
      if (!it->second.IsScalar() || !validCaseName(it->second.Scalar()))
        c.fail(it->second, path, "a name of letters, digits, '_', '-' and '.' (a folder name)", nodeText(it->second));
      rc.name = it->second.Scalar();
    } else if (k == "scene") {
      if (!it->second.IsScalar() || it->second.Scalar().empty())
        c.fail(it->second, path, "a scene file", nodeText(it->second));
      rc.sceneAsWritten = it->second.Scalar();
      const fs::path base = fs::path(c.file).parent_path();
      const fs::path written(rc.sceneAsWritten);
      rc.scenePath = (written.is_absolute() ? written : base / written).lexically_normal().string();
      if (!fs::is_regular_file(rc.scenePath))
        c.fail(it->second, path, "a scene file (relative to the suite's folder)", nodeText(it->second),
               "no such file: " + rc.scenePath);
    } else if (k == "set") {
      const std::vector<std::string> s = parseSetList(c, it->second, path);
      rc.sets.insert(rc.sets.end(), s.begin(), s.end());
      rc.setLine = it->second.Mark().line + 1;
    } else if (k == "snapshots") {
      rc.snapshots = parseSnapshots(c, it->second, path);
      rc.snapshotsLine = it->second.Mark().line + 1;
    } else if (k == "tolerances") {
      parseTolerances(c, it->second, path, rc.tolerances);
    } else {
      c.unknown(it->first, path, {"name", "scene", "set", "snapshots", "tolerances"});
    }
  }
  if (rc.name.empty()) c.fail(n, key + ".name", "a case name", "nothing");
  if (rc.scenePath.empty()) c.fail(n, key + ".scene", "a scene file", "nothing");
  return rc;
}

// The top-level keys other than cases, into the defaults.
void parseSuiteKeys(const Ctx& c, const YAML::Node& root, RegressSuite& suite, CaseDefaults& d) {
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k == "name") {
      if (!it->second.IsScalar() || !validCaseName(it->second.Scalar()))
        c.fail(it->second, k, "a name of letters, digits, '_', '-' and '.'", nodeText(it->second));
      suite.name = it->second.Scalar();
    } else if (k == "set") {
      d.sets = parseSetList(c, it->second, k);
      d.setLine = it->second.Mark().line + 1;
    } else if (k == "snapshots") {
      d.snapshots = parseSnapshots(c, it->second, k);
      d.snapshotsLine = it->second.Mark().line + 1;
    } else if (k == "tolerances") {
      parseTolerances(c, it->second, k, d.tolerances);
    } else if (k != "cases") {
      c.unknown(it->first, k, {"name", "set", "snapshots", "tolerances", "cases"});
    }
  }
}

}  // namespace

RegressSuite readRegressSuite(const std::string& path) {
  std::string text;
  if (const std::string why = readSceneFile(path, text); !why.empty())
    throw SceneError(path, 0, 0, "", "a readable suite file", "'" + path + "'", "it " + why);
  return readRegressSuiteFromString(text, path);
}

RegressSuite readRegressSuiteFromString(const std::string& text, const std::string& displayName) {
  const Ctx c{displayName};
  YAML::Node root = loadYamlDocument(text, displayName);
  if (!root.IsMap()) c.fail(root, "", "a map (name, set, snapshots, tolerances, cases)", nodeText(root));
  RegressSuite suite;
  suite.path = displayName;
  suite.name = fs::path(displayName).stem().string();
  CaseDefaults d;
  parseSuiteKeys(c, root, suite, d);
  const YAML::Node cases = root["cases"];
  if (!cases || !cases.IsSequence() || cases.size() == 0)
    c.fail(cases ? cases : root, "cases", "a non-empty list of cases", nodeText(cases));
  std::set<std::string> names;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string key = "cases[" + std::to_string(i) + "]";
    RegressCase rc = parseCase(c, cases[i], key, d);
    rc.index = i;
    if (!names.insert(rc.name).second)
      c.fail(cases[i]["name"], key + ".name", "a name no other case has", "'" + rc.name + "'");
    suite.cases.push_back(std::move(rc));
  }
  return suite;
}

std::vector<std::string> caseRunOverrides(const RegressCase& c) {
  std::vector<std::string> o = c.sets;
  std::string times;
  for (std::size_t i = 0; i < c.snapshots.size(); ++i) times += (i ? ", " : "") + c.snapshots[i];
  o.push_back("output.snapshots=[" + times + "]");
  o.push_back("output.movie=false");
  o.push_back("output.render=true");
  return o;
}

// Which suite key an override of caseRunOverrides came from, and its line.
std::pair<std::string, int> overrideOrigin(const RegressCase& c, const std::string& setArgument) {
  const std::string k = "cases[" + std::to_string(c.index) + "]";
  for (std::size_t i = 0; i < c.sets.size(); ++i) {
    if (setArgument != "--set '" + c.sets[i] + "'") continue;
    if (i < c.suiteSets) return {"set[" + std::to_string(i) + "]", c.suiteSetLine};
    return {k + ".set[" + std::to_string(i - c.suiteSets) + "]", c.setLine};
  }
  return {k + ".snapshots", c.snapshotsLine ? c.snapshotsLine : c.line};
}

Scene readCaseScene(const RegressSuite& suite, const RegressCase& c) {
  try {
    return readScene(c.scenePath, caseRunOverrides(c));
  } catch (const SceneError& e) {
    // An override that the scene refuses is the suite's error: name the suite file and the key.
    if (e.file.rfind("--set", 0) != 0) throw;
    const auto [key, line] = overrideOrigin(c, e.file);
    throw SceneError(suite.path, line ? line : c.line, line ? 1 : 0, key,
                     "an override the scene " + c.sceneAsWritten + " accepts", e.found, e.what());
  }
}

}  // namespace saw
