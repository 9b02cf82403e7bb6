#include "app/scene/regress_suite_reader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "app/run/field_files.h"
#include "app/scene/scene_input.h"
#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys.h"
#include "app/scene/scene_keys_reference.h"
#include "app/scene/scene_reader_internal.h"
#include "render/series_table.h"

namespace saw {
namespace {

namespace fs = std::filesystem;
using detail::MapReader;
using detail::SceneBuilder;

// The suite-level values every case starts from, and the suite being read.
struct SuiteReading {
  RegressSuite suite;
  std::vector<std::string> sets, snapshots{"0", "end"};
  int setLine = 0, snapshotsLine = 0;
  RegressTolerances tolerances;
};

std::string itemPath(const MapReader& m, const std::string& key, std::size_t i) {
  return m.pathOf(key) + "[" + std::to_string(i) + "]";
}

[[noreturn]] void failItem(const SceneBuilder& b, const MapReader& m, const std::string& key, std::size_t i,
                           const YAML::Node& item, const std::string& expected) {
  b.fail(b.locOf(item, m.value(key)), itemPath(m, key, i), expected, detail::describeFound(item));
}

// set: a list of 'key.path=value' overrides; returns them and the list's line.
std::vector<std::string> readSetList(MapReader& m, SceneBuilder& b, int& line) {
  const YAML::Node n = m.value("set");
  m.markRead("set");
  if (!n.IsSequence()) m.fail("set", "a list of 'key.path=value' overrides");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar() || n[i].Scalar().find('=') == std::string::npos)
      failItem(b, m, "set", i, n[i], "an override 'key.path=value'");
    out.push_back(n[i].Scalar());
  }
  line = m.locOf("set").line;
  return out;
}

// snapshots: a non-empty list of times >= 0 or 'end', kept as written.
std::vector<std::string> readSnapshotList(MapReader& m, SceneBuilder& b, int& line) {
  const YAML::Node n = m.value("snapshots");
  m.markRead("snapshots");
  if (!n.IsSequence() || n.size() == 0) m.fail("snapshots", "a non-empty list of times (e.g. [0, 0.5 s, end])");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node t = n[i];
    bool ok = t.IsScalar();
    if (ok && t.Scalar() != "end") {
      try {
        ok = parseQuantity(t.Scalar(), Quantity::Time) >= 0;
      } catch (const QuantityError&) {
        ok = false;
      }
    }
    if (!ok) failItem(b, m, "snapshots", i, t, "a time >= 0 or 'end'");
    out.push_back(t.Scalar());
  }
  line = m.locOf("snapshots").line;
  return out;
}

std::vector<std::string> comparableColumns() {
  std::vector<std::string> names;
  for (const SeriesColumn& col : seriesColumns())
    if (std::string(col.name) != "t") names.emplace_back(col.name);
  return names;
}

// series: series.csv column -> the largest deviation allowed; replaces the list it overlays.
void readSeriesTolerance(MapReader& m, RegressTolerances& t, SceneBuilder&) {
  if (!m.has("series")) return;
  MapReader cols = m.sub("series", comparableColumns());
  t.series.clear();
  for (auto it = cols.node().begin(); it != cols.node().end(); ++it) {
    const std::string col = it->first.Scalar();
    Real v = 0;
    cols.quantity(col, Quantity::Dimensionless, v, detail::Range::nonNegative());
    t.series.emplace_back(col, v);
  }
}

// A field file of a run's fields/ folder: fields_mean.csv or fields_NNNNNN.csv.
bool fieldFileName(const std::string& f) {
  if (f == "fields_mean.csv") return true;
  if (f.size() != 17 || f.rfind("fields_", 0) != 0 || f.substr(13) != ".csv") return false;
  return std::all_of(f.begin() + 7, f.begin() + 13, [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// fields: field file -> {column -> the largest deviation allowed}; replaces the list it overlays.
void readFieldTolerance(MapReader& m, RegressTolerances& t, SceneBuilder&) {
  if (!m.has("fields")) return;
  const YAML::Node node = m.value("fields");
  // The file names are the keys: those of the right form are accepted, any other is an unknown key
  // (with "did you mean fields_mean.csv").
  std::vector<std::string> files{"fields_mean.csv"};
  if (node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it)
      if (it->first.IsScalar() && fieldFileName(it->first.Scalar()) && it->first.Scalar() != "fields_mean.csv")
        files.push_back(it->first.Scalar());
  MapReader byFile = m.sub("fields", files);
  t.fields.clear();
  for (auto it = byFile.node().begin(); it != byFile.node().end(); ++it) {
    FieldTolerance ft;
    ft.file = it->first.Scalar();
    MapReader cols = byFile.sub(ft.file, fieldColumnNames());
    for (auto c = cols.node().begin(); c != cols.node().end(); ++c) {
      const std::string col = c->first.Scalar();
      Real v = 0;
      cols.quantity(col, Quantity::Dimensionless, v, detail::Range::nonNegative());
      ft.columns.emplace_back(col, v);
    }
    if (ft.columns.empty()) byFile.fail(ft.file, "a map of field columns to tolerances", "an empty map");
    t.fields.push_back(std::move(ft));
  }
}

bool validName(const std::string& s) {
  if (s.empty() || s.size() > 100 || s[0] == '.') return false;
  for (char ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.') return false;
  return true;
}

void readName(MapReader& m, std::string& out) {
  if (!m.has("name")) return;
  std::string s;
  m.text("name", s);
  if (!validName(s)) m.fail("name", "a name of letters, digits, '_', '-' and '.' (a folder name)");
  out = s;
}

// Rows are read, never written: a suite is not part of a resolved scene.
template <class O, class R>
SceneKey suiteRow(const char* name, const char* type, const char* meaning, R read) {
  SceneKey k = detail::customKey<O>(name, "", type, meaning, read, [](std::string&, int, const O&, const Scene&) {});
  k.inResolvedScene = false;
  return k;
}

SceneKey notWritten(SceneKey k) {
  k.inResolvedScene = false;
  for (SceneKey& c : k.keys) c = notWritten(c);
  return k;
}

template <class O>
SceneKey tolerancesRow(RegressTolerances& (*of)(O&)) {
  using namespace detail;
  return notWritten(mapKey<O, RegressTolerances>(
      "tolerances", of, "how far a case's outputs may differ from the baseline and still pass",
      {mapKey<RegressTolerances, RegressTolerances>(
           "image", [](RegressTolerances& t) -> RegressTolerances& { return t; },
           "the image comparison of the snapshots (render/image_compare.h)",
           {integerKey<RegressTolerances, std::int64_t>("bad_pixels", &RegressTolerances::badPixels, "", 0,
                                                        1000000000, "pixels allowed to differ beyond the threshold"),
            integerKey<RegressTolerances, int>("threshold", &RegressTolerances::threshold, "", 0, 255,
                                               "the per-channel difference a pixel may have and still match")}),
       suiteRow<RegressTolerances>("series", "map",
                                   "series.csv columns compared, each with its largest absolute deviation in the "
                                   "column's SI unit; a column not listed is not compared",
                                   readSeriesTolerance),
       suiteRow<RegressTolerances>("fields", "map",
                                   "coarse-grained field files of the run (fields_mean.csv, fields_NNNNNN.csv; the "
                                   "case's scene or set must write output.fields), each a map of its columns to the "
                                   "largest absolute deviation allowed over the grid's nodes; a file not listed is "
                                   "not compared",
                                   readFieldTolerance),
       wordKey<RegressTolerances, bool>("state_hash", &RegressTolerances::stateHashMustMatch, "",
                                        {{"report", false}, {"must_match", true}},
                                        "a differing final state hash: reported, or a failure")}));
}

RegressTolerances& suiteTolerances(SuiteReading& r) { return r.tolerances; }
RegressTolerances& caseTolerances(RegressCase& c) { return c.tolerances; }

// The scene of a case, relative to the suite file's folder; it must exist.
void readCaseSceneKey(MapReader& m, RegressCase& c, SceneBuilder& b) {
  if (!m.has("scene")) return;
  m.text("scene", c.sceneAsWritten);
  if (c.sceneAsWritten.empty()) m.fail("scene", "a scene file");
  const fs::path written(c.sceneAsWritten);
  const fs::path base = fs::path(b.topName).parent_path();
  c.scenePath = (written.is_absolute() ? written : base / written).lexically_normal().string();
  if (!fs::is_regular_file(c.scenePath))
    m.fail("scene", "a scene file (relative to the suite's folder)", "no such file: " + c.scenePath);
}

std::vector<SceneKey> caseRows() {
  return {
      suiteRow<RegressCase>("name", "text", "the case's name, of letters, digits, '_', '-' and '.' (its folder)",
                            [](MapReader& m, RegressCase& c, SceneBuilder&) { readName(m, c.name); }),
      suiteRow<RegressCase>("scene", "text", "the scene file, relative to the suite's folder", readCaseSceneKey),
      suiteRow<RegressCase>("set", "list of overrides", "'key.path=value' overrides after the suite's",
                            [](MapReader& m, RegressCase& c, SceneBuilder& b) {
                              if (!m.has("set")) return;
                              const std::vector<std::string> s = readSetList(m, b, c.setLine);
                              c.sets.insert(c.sets.end(), s.begin(), s.end());
                            }),
      suiteRow<RegressCase>("snapshots", "list of times", "the snapshot times, instead of the suite's",
                            [](MapReader& m, RegressCase& c, SceneBuilder& b) {
                              if (m.has("snapshots")) c.snapshots = readSnapshotList(m, b, c.snapshotsLine);
                            }),
      tolerancesRow<RegressCase>(caseTolerances),
  };
}

// cases: each entry starts from the suite's values; names are unique.
void readCases(MapReader& m, SuiteReading& r, SceneBuilder& b) {
  const YAML::Node n = m.value("cases");
  m.markRead("cases");
  if (!n.IsSequence() || n.size() == 0) m.fail("cases", "a non-empty list of cases");
  const SceneKey& caseTable = *detail::findKey(regressSuiteKeys(), "cases");
  std::set<std::string> names;
  for (std::size_t i = 0; i < n.size(); ++i) {
    RegressCase c;
    c.index = i;
    c.line = b.locOf(n[i], n).line;
    c.sets = r.sets;
    c.suiteSets = r.sets.size();
    c.suiteSetLine = r.setLine;
    c.snapshots = r.snapshots;
    c.snapshotsLine = r.snapshotsLine;
    c.tolerances = r.tolerances;
    if (!n[i].IsMap()) failItem(b, m, "cases", i, n[i], "a map (name, scene, set, snapshots, tolerances)");
    MapReader entry(b, n[i], itemPath(m, "cases", i), detail::keyNames(caseTable));
    detail::readKeys(caseTable, entry, &c, b);
    if (c.name.empty()) entry.fail("name", "a case name");
    if (c.scenePath.empty()) entry.fail("scene", "a scene file");
    if (!names.insert(c.name).second) entry.fail("name", "a name no other case has");
    r.suite.cases.push_back(std::move(c));
  }
}

SceneKey buildSuiteTable() {
  SceneKey root = detail::keyRow<SuiteReading>("", "", "map", "a regression suite file");
  root.childOwner = typeid(SuiteReading);
  root.inResolvedScene = false;
  SceneKey cases = suiteRow<SuiteReading>("cases", "list of maps", "the cases, each a scene run and its checks", readCases);
  cases.keys = caseRows();
  cases.childOwner = typeid(RegressCase);
  root.keys = {
      suiteRow<SuiteReading>("name", "text", "the suite's name (default: the file's stem)",
                             [](MapReader& m, SuiteReading& r, SceneBuilder&) { readName(m, r.suite.name); }),
      suiteRow<SuiteReading>("set", "list of overrides", "'key.path=value' overrides applied to every case",
                             [](MapReader& m, SuiteReading& r, SceneBuilder& b) {
                               if (m.has("set")) r.sets = readSetList(m, b, r.setLine);
                             }),
      suiteRow<SuiteReading>("snapshots", "list of times", "the snapshot times of every case (default [0, end])",
                             [](MapReader& m, SuiteReading& r, SceneBuilder& b) {
                               if (m.has("snapshots")) r.snapshots = readSnapshotList(m, b, r.snapshotsLine);
                             }),
      tolerancesRow<SuiteReading>(suiteTolerances),
      std::move(cases),
  };
  // cases last in the table: every case starts from the suite-level values read before it.
  for (SceneKey& k : root.keys) k.inResolvedScene = false;
  return root;
}

constexpr const char* kRegressIntro =
    "Every key of a `sawtooth regress` suite file (docs/REGRESS.md), generated from the reader's own key\n"
    "table by `sawtooth keys --regress --markdown` (a test fails when this file differs from it). The\n"
    "suite's `set`, `snapshots` and `tolerances` apply to every case; a case's `set` adds to the suite's,\n"
    "its `snapshots` and each `tolerances` entry replace the suite's. A key the table does not hold, a\n"
    "wrong value or a missing `cases[].name` / `cases[].scene` is exit 2 naming the file, line, column and\n"
    "key path.";


}  // namespace

const SceneKey& regressSuiteKeys() {
  static const SceneKey table = buildSuiteTable();
  return table;
}

std::string regressSuiteKeysMarkdown() {
  return inputKeysMarkdown(regressSuiteKeys(), "Regression suite keys", kRegressIntro);
}

RegressSuite readRegressSuite(const std::string& path) {
  std::string text;
  if (const std::string why = readSceneFile(path, text); !why.empty())
    throw SceneError(path, 0, 0, "", "a readable suite file", "'" + path + "'", "it " + why);
  return readRegressSuiteFromString(text, path);
}

RegressSuite readRegressSuiteFromString(const std::string& text, const std::string& displayName) {
  const YAML::Node root = loadYamlDocument(text, displayName);
  SceneBuilder b(displayName);
  SuiteReading r;
  r.suite.path = displayName;
  r.suite.name = fs::path(displayName).stem().string();
  MapReader m(b, root, "", detail::keyNames(regressSuiteKeys()));
  if (!m.has("cases")) m.fail("cases", "a non-empty list of cases");
  detail::readKeys(regressSuiteKeys(), m, &r, b);
  return std::move(r.suite);
}

}  // namespace saw
