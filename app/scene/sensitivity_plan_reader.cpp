#include "app/scene/sensitivity_plan_reader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "app/scene/claims_reader.h"
#include "app/scene/scene_input.h"
#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys.h"
#include "app/scene/scene_keys_reference.h"
#include "app/scene/scene_reader_internal.h"

namespace saw {
namespace {

using detail::MapReader;
using detail::SceneBuilder;

// The plan being read, and what its rows need beyond it.
struct PlanReading {
  SensitivityPlan plan;
  bool quick = false;                         // --quick: the quick: setting replaces setting:
  const FigureScenes* figures = nullptr;
  SensitivitySetting quickSetting;            // the quick: block, read (and checked) in any case
  SensitivitySetting* setting = nullptr;      // the setting the set and scenes rows read into
};

// One parameter being read: the keys and baseline its plain values need.
struct ParameterReading {
  SensitivityParameter parameter;
  std::vector<std::string> keys;
  std::string baseline;
  const PlanReading* plan = nullptr;
};

// One value of a parameter written as a map.
struct ValueReading {
  SensitivityValue value;
  bool quick = false;
};

// Rows are read, never written: a plan is not part of a resolved scene.
template <class O, class R>
SceneKey planRow(const char* name, const char* type, const char* meaning, R read) {
  SceneKey k = detail::customKey<O>(name, "", type, meaning, read, [](std::string&, int, const O&, const Scene&) {});
  k.inResolvedScene = false;
  return k;
}

// A row with nested rows, whose reading walks them itself.
SceneKey withKeys(SceneKey k, std::vector<SceneKey> keys, std::type_index childOwner) {
  k.keys = std::move(keys);
  k.childOwner = childOwner;
  return k;
}

std::string itemPath(const MapReader& m, const std::string& key, std::size_t i) {
  return m.pathOf(key) + "[" + std::to_string(i) + "]";
}

[[noreturn]] void failAt(const SceneBuilder& b, const YAML::Node& at, const YAML::Node& fallback,
                         const std::string& path, const std::string& expected, const std::string& found,
                         const std::string& note = {}) {
  b.fail(b.locOf(at, fallback), path, expected, found, note);
}

// The list under key (read; a failure unless it is one); required: it must have an entry.
YAML::Node listOf(MapReader& m, const std::string& key, const std::string& expected, std::size_t atLeast) {
  const YAML::Node n = m.value(key);
  m.markRead(key);
  if (!n.IsSequence() || n.size() < atLeast) m.fail(key, expected);
  return n;
}

// A list of 'key.path=value' overrides.
std::vector<std::string> readOverrides(MapReader& m, const std::string& key, SceneBuilder& b) {
  const YAML::Node n = listOf(m, key, "a list of 'key.path=value' overrides", 0);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string s = n[i].IsScalar() ? n[i].Scalar() : "";
    if (s.find('=') == std::string::npos || s.front() == '=')
      failAt(b, n[i], n, itemPath(m, key, i), "a 'key.path=value' override", detail::describeFound(n[i]));
    out.push_back(s);
  }
  return out;
}

// A list of figure names ("fig7", or "7"), each in the paper's figures; in the list's order.
std::vector<std::string> readFigures(MapReader& m, const std::string& key, const FigureScenes& table,
                                     SceneBuilder& b) {
  std::vector<std::string> names;
  for (const auto& [f, stems] : table) names.push_back(f);
  const std::string expected = "a list of figure names (" + wordList(names) + ")";
  const YAML::Node n = listOf(m, key, expected, 1);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    std::string w = n[i].IsScalar() ? n[i].Scalar() : "";
    if (!w.empty() && w.find_first_not_of("0123456789") == std::string::npos) w = "fig" + w;
    if (std::find(names.begin(), names.end(), w) == names.end())
      failAt(b, n[i], n, itemPath(m, key, i), "a figure name (" + wordList(names) + ")", detail::describeFound(n[i]),
             w.empty() ? "" : detail::suggestion(w, names));
    if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

std::vector<std::string> stemsOf(const FigureScenes& table, const std::vector<std::string>& figures) {
  std::vector<std::string> stems;
  for (const auto& [f, s] : table)
    if (figures.empty() || std::count(figures.begin(), figures.end(), f))
      for (const std::string& stem : s)
        if (std::find(stems.begin(), stems.end(), stem) == stems.end()) stems.push_back(stem);
  return stems;
}

// A time such as '60 s', kept as written (the scene reader converts it in the study's scene).
SceneKey timeRow(const char* name, std::string SensitivityScene::*field, detail::Range range, const char* meaning) {
  SceneKey k = planRow<SensitivityScene>(name, "", meaning, [name, field, range](MapReader& m, SensitivityScene& s, SceneBuilder&) {
    Real checked = 0;
    if (m.quantity(name, Quantity::Time, checked, range)) s.*field = m.value(name).Scalar();
  });
  return detail::describedAs(k, Quantity::Time, range);
}

std::vector<SceneKey> sceneRows() {
  return {
      detail::integerKey<SensitivityScene, int>("seeds", &SensitivityScene::seeds, "", 1, 100,
                                                "the seeds of each of its points (default: the scene's sweep's)"),
      timeRow("duration", &SensitivityScene::duration, detail::Range::positive(), "its solver.duration (default: the scene's)"),
      timeRow("average_from", &SensitivityScene::averageFrom, detail::Range::nonNegative(), "its sweep.average_from (default: the scene's)"),
      planRow<SensitivityScene>("vary", "map", "its sweep.vary block instead of the scene's (docs/SCENES.md `sweep`)",
                                [](MapReader& m, SensitivityScene& s, SceneBuilder&) {
                                  if (!m.has("vary")) return;
                                  (void)m.sub("vary", {});
                                  YAML::Emitter e;
                                  e << m.value("vary");
                                  s.varyYaml = e.c_str();
                                }),
  };
}

// scenes: by figure scene stem, what the study changes in that scene.
void readScenes(const SceneKey& self, MapReader& m, PlanReading& r, SceneBuilder& b) {
  if (!m.has("scenes")) return;
  MapReader scenes = m.sub("scenes", stemsOf(*r.figures, {}));
  for (auto it = scenes.node().begin(); it != scenes.node().end(); ++it) {
    const std::string stem = it->first.Scalar();
    MapReader sc = scenes.sub(stem, detail::keyNames(self));
    detail::readKeys(self, sc, &r.setting->scenes[stem], b);
  }
}

std::vector<SceneKey> settingRows() {
  SceneKey scenes = planRow<PlanReading>("scenes", "map by stem",
                                         "by figure scene (scenes/<stem>.yaml): its seeds, run length, averaging "
                                         "window and vary block in the study",
                                         [](MapReader&, PlanReading&, SceneBuilder&) {});
  scenes.read = [](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    readScenes(self, m, detail::ownerAs<PlanReading>(o), b);
  };
  return {
      planRow<PlanReading>("set", "list of overrides",
                           "'key.path=value' overrides applied to every run of every point, before the point's own",
                           [](MapReader& m, PlanReading& r, SceneBuilder& b) {
                             if (m.has("set")) r.setting->sets = readOverrides(m, "set", b);
                           }),
      withKeys(std::move(scenes), sceneRows(), typeid(SensitivityScene)),
  };
}

// setting: and quick: have the same keys; each reads into its own SensitivitySetting.
SceneKey settingRow(const char* name, const char* meaning, SensitivitySetting& (*into)(PlanReading&)) {
  SceneKey k = planRow<PlanReading>(name, "map", meaning, [](MapReader&, PlanReading&, SceneBuilder&) {});
  k.read = [into](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    PlanReading& r = detail::ownerAs<PlanReading>(o);
    if (!m.has(self.name)) return;
    MapReader sub = m.sub(self.name, detail::keyNames(self));
    r.setting = &into(r);
    detail::readKeys(self, sub, &r, b);
  };
  return withKeys(std::move(k), settingRows(), typeid(PlanReading));
}

// claims: claim id of scenes/claims.yaml -> the figures whose runs it reads (those its claim names, at least).
void readClaims(MapReader& m, PlanReading& r, SceneBuilder& b) {
  SensitivityPlan& p = r.plan;
  MapReader claims = m.sub("claims", p.claimsFile.ids());
  if (claims.node().size() == 0) m.fail("claims", "a map of claim id to the figures its runs need");
  for (auto it = claims.node().begin(); it != claims.node().end(); ++it) {
    const std::string id = it->first.Scalar();
    const PaperClaim& info = *p.claimsFile.find(id);
    const std::vector<std::string> figs = readFigures(claims, id, *r.figures, b);
    const std::vector<std::string> have = stemsOf(*r.figures, figs);
    for (const std::string& stem : stemsOf(*r.figures, info.figures))
      if (std::find(have.begin(), have.end(), stem) == have.end())
        claims.fail(id, std::string("figures whose runs include ") + stem + " (" + p.claimsFile.path + " names " +
                            info.figures.front() + (info.figures.size() > 1 ? " and more" : "") + ")");
    p.claims.push_back(id);
    p.claimFigures[id] = figs;
  }
}

std::vector<SceneKey> valueRows() {
  return {
      planRow<ValueReading>("value", "text", "the value's label (in the tables and the point's folder name); required",
                            [](MapReader& m, ValueReading& v, SceneBuilder&) {
                              if (!m.text("value", v.value.label) || v.value.label.empty()) m.fail("value", "the value's label");
                            }),
      planRow<ValueReading>("set", "list of overrides", "the value's 'key.path=value' overrides (none: the baseline)",
                            [](MapReader& m, ValueReading& v, SceneBuilder& b) {
                              if (m.has("set")) v.value.sets = readOverrides(m, "set", b);
                            }),
      // quick: the overrides of a --quick smoke run, for a value whose own (a 30 s run) would dwarf it.
      planRow<ValueReading>("quick", "list of overrides", "the overrides instead of set: under --quick",
                            [](MapReader& m, ValueReading& v, SceneBuilder& b) {
                              if (!m.has("quick")) return;
                              if (!m.has("set"))
                                m.fail("quick", "quick: beside a set: (it replaces that set: under --quick)");
                              const std::vector<std::string> q = readOverrides(m, "quick", b);
                              if (v.quick) v.value.sets = q;
                            }),
  };
}

// values: each a label (with keys:: the value of every key) or a map {value, set, quick}; labels unique,
// exactly one of them the baseline.
void readValues(const SceneKey& self, MapReader& m, ParameterReading& pr, SceneBuilder& b) {
  if (!m.has("values")) m.fail("values", "a list of at least two values");
  const YAML::Node vs = listOf(m, "values", "a list of at least two values", 2);
  std::set<std::string> labels;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const std::string path = itemPath(m, "values", i);
    ValueReading v{{}, pr.plan->quick};
    if (vs[i].IsMap()) {
      MapReader vm(b, vs[i], path, detail::keyNames(self));
      detail::readKeys(self, vm, &v, b);
      if (!vm.has("value")) vm.fail("value", "the value's label");
    } else {
      v.value.label = vs[i].IsScalar() ? vs[i].Scalar() : "";
      if (v.value.label.empty())
        failAt(b, vs[i], vs, path, "a value, or a map {value: LABEL, set: [key=value, ...]}", detail::describeFound(vs[i]));
      if (pr.keys.empty())
        failAt(b, vs[i], vs, path, "a map {value: LABEL, set: [...]} (the parameter has no keys:)", "'" + v.value.label + "'");
      if (v.value.label != pr.baseline)
        for (const std::string& k : pr.keys) v.value.sets.push_back(k + "=" + v.value.label);
    }
    if (!labels.insert(v.value.label).second) failAt(b, vs[i], vs, path, "a value not listed before", "'" + v.value.label + "' again");
    pr.parameter.values.push_back(std::move(v.value));
  }
  const auto& values = pr.parameter.values;
  const long bases = std::count_if(values.begin(), values.end(), [](const SensitivityValue& v) { return v.baseline(); });
  if (bases != 1)
    failAt(b, vs, vs, m.pathOf("values"), "exactly one baseline value (no set:, or the baseline: value)", std::to_string(bases));
}

std::vector<SceneKey> parameterRows() {
  SceneKey values = planRow<ParameterReading>(
      "values", "list of values or maps",
      "at least two: each a label (with keys:, the value every key takes) or {value, set, quick}; exactly one is "
      "the baseline (no set:, or the baseline: value)",
      [](MapReader&, ParameterReading&, SceneBuilder&) {});
  values.read = [](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    readValues(self, m, detail::ownerAs<ParameterReading>(o), b);
  };
  return {
      planRow<ParameterReading>("reason", "text", "one line: why the range is physically plausible; required",
                                [](MapReader& m, ParameterReading& pr, SceneBuilder&) {
                                  if (!m.text("reason", pr.parameter.reason) || pr.parameter.reason.empty())
                                    m.fail("reason", "a one-line physical reason for the range");
                                }),
      planRow<ParameterReading>("keys", "list of key paths", "the scene keys a plain value sets, each to the value",
                                [](MapReader& m, ParameterReading& pr, SceneBuilder& b) {
                                  if (!m.has("keys")) return;
                                  const YAML::Node n = listOf(m, "keys", "a list of key paths", 1);
                                  for (std::size_t i = 0; i < n.size(); ++i) {
                                    if (!n[i].IsScalar() || n[i].Scalar().empty())
                                      failAt(b, n[i], n, itemPath(m, "keys", i), "a key path", detail::describeFound(n[i]));
                                    pr.keys.push_back(n[i].Scalar());
                                  }
                                }),
      planRow<ParameterReading>("baseline", "text", "the value paper_common uses; required with keys:",
                                [](MapReader& m, ParameterReading& pr, SceneBuilder&) {
                                  if (!pr.keys.empty() && !m.has("baseline"))
                                    m.fail("baseline", "the value that paper_common uses (with keys:)");
                                  m.text("baseline", pr.baseline);
                                }),
      withKeys(std::move(values), valueRows(), typeid(ValueReading)),
      planRow<ParameterReading>("figures", "list of figures",
                                "its points run these figures only (default: every figure the claims need)",
                                [](MapReader& m, ParameterReading& pr, SceneBuilder& b) {
                                  if (m.has("figures")) pr.parameter.figures = readFigures(m, "figures", *pr.plan->figures, b);
                                }),
      planRow<ParameterReading>("cross", "true or false", "false: the automatic crosses never choose it (default true)",
                                [](MapReader& m, ParameterReading& pr, SceneBuilder&) {
                                  m.boolean("cross", pr.parameter.autoCross);
                                }),
  };
}

bool plainName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

void readParameters(const SceneKey& self, MapReader& m, PlanReading& r, SceneBuilder& b) {
  if (!m.has("parameters")) m.fail("parameters", "a map of parameters");
  MapReader ps = m.sub("parameters", {});
  if (ps.node().size() == 0) m.fail("parameters", "a map of parameters");
  for (auto it = ps.node().begin(); it != ps.node().end(); ++it) {
    const std::string name = it->first.Scalar();
    if (!plainName(name)) ps.fail(name, "a name of letters, digits and '_'");
    ParameterReading pr;
    pr.parameter.name = name;
    pr.parameter.line = ps.locOf(name).line;
    pr.plan = &r;
    MapReader pm = ps.sub(name, detail::keyNames(self));
    detail::readKeys(self, pm, &pr, b);
    r.plan.parameters.push_back(std::move(pr.parameter));
  }
}

// cross: {auto: N}, or a list of parameter pairs [a, b].
void readCrosses(MapReader& m, PlanReading& r, SceneBuilder& b) {
  if (!m.has("cross")) return;
  SensitivityPlan& p = r.plan;
  if (m.value("cross").IsMap()) {
    MapReader c = m.sub("cross", {"auto"});
    std::string n;
    if (!c.text("auto", n) || (n != "2" && n != "3" && n != "4")) c.fail("auto", "the number of parameters to cross, 2 to 4");
    p.autoCross = n[0] - '0';
    return;
  }
  const YAML::Node n = listOf(m, "cross", "a list of parameter pairs [a, b], or {auto: N}", 0);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = itemPath(m, "cross", i);
    if (!n[i].IsSequence() || n[i].size() != 2) failAt(b, n[i], n, path, "a pair [a, b] of parameter names", detail::describeFound(n[i]));
    std::string ab[2];
    for (std::size_t j = 0; j < 2; ++j) {
      ab[j] = n[i][j].IsScalar() ? n[i][j].Scalar() : "";
      const bool known = std::any_of(p.parameters.begin(), p.parameters.end(), [&](const SensitivityParameter& q) { return q.name == ab[j]; });
      if (!known) failAt(b, n[i][j], n[i], path, "a parameter listed under parameters:", detail::describeFound(n[i][j]));
    }
    if (ab[0] == ab[1]) failAt(b, n[i], n, path, "two different parameters", "'" + ab[0] + "' twice");
    p.crosses.emplace_back(ab[0], ab[1]);
  }
}

// cross.auto, read by the cross row (a list or this map).
SceneKey autoRow() {
  SceneKey k = planRow<PlanReading>("auto", "integer", "the number of parameters to cross", [](MapReader&, PlanReading&, SceneBuilder&) {});
  k.range = "in [2, 4]";
  return k;
}

SensitivitySetting& planSetting(PlanReading& r) { return r.plan.setting; }
SensitivitySetting& quickSetting(PlanReading& r) { return r.quickSetting; }

SceneKey buildPlanTable() {
  SceneKey root = detail::keyRow<PlanReading>("", "", "map", "a sensitivity plan file");
  root.childOwner = typeid(PlanReading);
  root.inResolvedScene = false;
  SceneKey parameters = planRow<PlanReading>("parameters", "map by parameter",
                                             "the parameters varied one at a time, by name (letters, digits, '_'); "
                                             "required",
                                             [](MapReader&, PlanReading&, SceneBuilder&) {});
  parameters.read = [](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    readParameters(self, m, detail::ownerAs<PlanReading>(o), b);
  };
  SceneKey quick = settingRow("quick", "the setting of `sensitivity --quick` (a smoke test), the same keys", quickSetting);
  const auto readQuick = quick.read;
  quick.read = [readQuick](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    PlanReading& r = detail::ownerAs<PlanReading>(o);
    if (r.quick && !m.has("quick")) m.fail("quick", "a quick: setting for --quick");
    readQuick(self, m, o, b);
    if (r.quick) r.plan.setting = r.quickSetting;
  };
  SceneKey setting = settingRow("setting", "the setting of every run; required", planSetting);
  const auto readSetting = setting.read;
  setting.read = [readSetting](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    if (!m.has("setting")) m.fail("setting", "a setting: map {set: [...], scenes: {...}}");
    readSetting(self, m, o, b);
  };
  root.keys = {
      planRow<PlanReading>("name", "text", "the plan's name (default: the file's stem)",
                           [](MapReader& m, PlanReading& r, SceneBuilder&) { m.text("name", r.plan.name); }),
      planRow<PlanReading>("setting_note", "text", "one line for the report: why this setting",
                           [](MapReader& m, PlanReading& r, SceneBuilder&) { m.text("setting_note", r.plan.settingNote); }),
      std::move(setting),
      std::move(quick),
      planRow<PlanReading>("claims", "map of claim id to figures",
                           "the claims evaluated (ids of scenes/claims.yaml), each with the figures whose runs it "
                           "reads; required",
                           [](MapReader& m, PlanReading& r, SceneBuilder& b) {
                             if (!m.has("claims")) m.fail("claims", "a map of claim id to figures");
                             readClaims(m, r, b);
                           }),
      withKeys(std::move(parameters), parameterRows(), typeid(ParameterReading)),
      withKeys(planRow<PlanReading>("cross", "map or list of pairs",
                                    "the crossed pairs: a list of [a, b], or {auto: N} for every pair of the N "
                                    "parameters that move the claims disagreeing at the baseline most",
                                    readCrosses),
               {autoRow()},
               typeid(PlanReading)),
      withKeys(planRow<PlanReading>("confirm", "map",
                                    "where a verdict differs from the baseline's, the point and the baseline run "
                                    "again at this setting (under --quick: at the quick setting)",
                                    [](MapReader& m, PlanReading& r, SceneBuilder& b) {
                                      if (!m.has("confirm")) return;
                                      MapReader c = m.sub("confirm", {"set"});
                                      r.plan.confirm = true;
                                      const std::vector<std::string> sets =
                                          c.has("set") ? readOverrides(c, "set", b) : std::vector<std::string>{};
                                      r.plan.confirmSets = r.quick ? r.plan.setting.sets : sets;
                                    }),
               {planRow<PlanReading>("set", "list of overrides", "the overrides instead of setting.set",
                                     [](MapReader&, PlanReading&, SceneBuilder&) {})},
               typeid(PlanReading)),
  };
  for (SceneKey& k : root.keys) k.inResolvedScene = false;
  return root;
}

constexpr const char* kPlanIntro =
    "Every key of a `sawtooth sensitivity` plan file (scenes/sensitivity.yaml; the study is\n"
    "docs/SENSITIVITY.md), generated from the reader's own key table by `sawtooth keys --sensitivity\n"
    "--markdown` (a test fails when this file differs from it). `<stem>` is a figure scene\n"
    "(scenes/<stem>.yaml) and `<parameter>` a parameter's name. A key the table does not hold (with \"did\n"
    "you mean\"), a wrong value, an unknown claim, figure or parameter is exit 2 naming the file, line,\n"
    "column and key path, before anything runs.";

}  // namespace

const SceneKey& sensitivityPlanKeys() {
  static const SceneKey table = buildPlanTable();
  return table;
}

std::string sensitivityPlanKeysMarkdown() {
  return inputKeysMarkdown(sensitivityPlanKeys(), "Sensitivity plan keys", kPlanIntro);
}

SensitivityPlan readSensitivityPlan(const std::string& path, bool quick, const FigureScenes& figures) {
  std::string text;
  if (const std::string why = readSceneFile(path, text); !why.empty())
    throw SceneError(path, 0, 0, "", "a readable sensitivity plan file", "'" + path + "'", "it " + why);
  return readSensitivityPlanFromString(text, path, quick, figures);
}

SensitivityPlan readSensitivityPlanFromString(const std::string& text, const std::string& displayName, bool quick,
                                              const FigureScenes& figures) {
  const YAML::Node root = loadYamlDocument(text, displayName);
  SceneBuilder b(displayName);
  PlanReading r;
  r.quick = quick;
  r.figures = &figures;
  r.plan.path = displayName;
  r.plan.name = std::filesystem::path(displayName).stem().string();
  r.plan.claimsFile = readClaimsFile(defaultClaimsPath());
  MapReader m(b, root, "", detail::keyNames(sensitivityPlanKeys()));
  detail::readKeys(sensitivityPlanKeys(), m, &r, b);
  return std::move(r.plan);
}

std::string studySceneYaml(const std::string& sourcePath, const SensitivityScene* sc) {
  std::string text;
  if (const std::string why = readSceneFile(sourcePath, text); !why.empty())
    throw SceneError(sourcePath, 0, 0, "", "a readable scene file", "'" + sourcePath + "'", "it " + why);
  YAML::Node n = loadYamlDocument(text, sourcePath);
  YAML::Node sw = n["sweep"];
  if (!sw || !sw.IsMap()) sw = n["sweep"] = YAML::Node(YAML::NodeType::Map);
  sw.remove("quick");
  sw.remove("early_window");  // the figures report's second window; the study reads its runs over its own
  sw["render"] = false;
  if (sc && sc->seeds > 0) sw["seeds"] = sc->seeds;
  if (sc && !sc->averageFrom.empty()) sw["average_from"] = sc->averageFrom;
  if (sc && !sc->varyYaml.empty()) sw["vary"] = YAML::Load(sc->varyYaml);
  if (sc && !sc->duration.empty()) n["solver"]["duration"] = sc->duration;
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

}  // namespace saw
