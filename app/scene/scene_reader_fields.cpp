// The readers of the keys that one plain row cannot read: lists, the species pair map, names with a
// pattern, and values that set two members. The rows of app/scene/scene_keys.cpp call them. Checks that
// involve one value live here; checks across values wait for SceneBuilder::finalize().
#include <algorithm>
#include <climits>
#include <filesystem>
#include <regex>

#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys.h"

namespace saw::detail {

namespace {

bool isSpeciesName(const std::string& s) {
  // No '-': friction pair keys are written "a-b".
  static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, re);
}

const SceneKey& speciesRow() {
  static const SceneKey* row = findKey(sceneKeys(), "species");
  return *row;
}

// The material keys a new material's entry leaves out ("density", "wall_friction.dynamic"), in table order.
void missingMaterialKeys(const SceneKey& map, const YAML::Node& node, const std::string& prefix,
                         std::vector<std::string>& out) {
  for (const SceneKey& k : map.keys) {
    if (!k.newMaterial) continue;
    const YAML::Node v = node.IsDefined() && node.IsMap() ? node[k.name] : YAML::Node();
    if (!k.keys.empty()) missingMaterialKeys(k, v, prefix + k.name + ".", out);
    else if (!v.IsDefined() || v.IsNull()) out.push_back(prefix + k.name);
  }
}

}  // namespace

void SceneBuilder::applySections(const MapReader& root) {
  MapReader m = root;
  readKeys(sceneKeys(), m, &scene, *this);
}

void SceneBuilder::applySceneName(MapReader& m, Scene& s) {
  std::string name;
  if (!m.text("name", name)) return;
  static const std::regex re("[A-Za-z0-9_.-]+");
  if (!std::regex_match(name, re))
    m.fail("name", "a scene name of letters, digits, '_', '.' or '-' (it names the output folder)");
  s.name = name;
}

void SceneBuilder::applyGateOpenTime(MapReader& m, Gate& g) {
  Real t = g.enabled ? g.openTime : -1;
  if (m.quantityOr("open_time", Quantity::Time, t, Range::nonNegative(), "never", -1)) {
    g.enabled = t >= 0;
    if (g.enabled) g.openTime = t;
  }
}

void SceneBuilder::applyInitialFile(MapReader& m, InitialState& st) {
  if (m.text("file", st.file) && !st.file.empty() && std::filesystem::path(st.file).is_relative()) {
    // A path in a scene file is relative to that file; one given with --set, to the working folder.
    const Loc at = m.locOf("file");
    if (at.file.rfind("--set", 0) != 0) st.file = (std::filesystem::path(at.file).parent_path() / st.file).string();
  }
}

void SceneBuilder::applyInitialCheckpoint(MapReader& m, InitialState& st) {
  if (m.text("checkpoint", st.checkpoint) && !st.checkpoint.empty() &&
      std::filesystem::path(st.checkpoint).is_relative()) {
    // Relative to the scene file, as initial_state.file; with --set, to the working folder.
    const Loc at = m.locOf("checkpoint");
    if (at.file.rfind("--set", 0) != 0)
      st.checkpoint = (std::filesystem::path(at.file).parent_path() / st.checkpoint).string();
  }
}

void SceneBuilder::applyInitialTypes(MapReader& m, InitialState& st) {
  if (!m.has("types")) return;
  m.markRead("types");
  const YAML::Node list = m.value("types");
  const std::string expected = "a list of species names, one per LAMMPS atom type (types: [steel, plastic])";
  if (!list.IsSequence()) m.fail("types", expected);
  st.types.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsScalar()) m.fail("types", expected);
    st.types.push_back(list[i].as<std::string>());
  }
}

void SceneBuilder::applySpeciesList(MapReader& root) {
  if (!root.has("species")) return;
  root.markRead("species");
  const YAML::Node list = root.value("species");
  const std::string expected = "a list of 1 to 8 species";
  if (!list.IsSequence()) root.fail("species", expected);
  if (list.size() < 1 || list.size() > 8)
    fail(root.locOf("species"), "species", expected,
         "a list of " + std::to_string(list.size()));
  // The new list replaces the old one; an entry named like an old species starts from it (so
  // "{name: plastic, count: 150}" keeps plastic's material), a new name gives its whole material.
  const std::vector<Species> old = scene.species;
  forget("species");
  record("species", root.locOf("species"));
  std::vector<Species> fresh;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "species[" + std::to_string(i) + "]";
    MapReader m(*this, list[i], path, keyNames(speciesRow()));
    for (const char* required : {"name", "count"})
      if (!m.has(required))
        fail(locOf(list[i], list), path + "." + required,
             std::string(required[0] == 'n' ? "a species name" : "a bead count"), "nothing",
             "every species needs 'name' and 'count'");
    std::string name = m.value("name").IsScalar() ? m.value("name").Scalar() : "";
    const std::vector<Species> known = knownMaterials(old);
    auto same = std::find_if(known.begin(), known.end(), [&](const Species& k) { return k.name == name; });
    Species s = same != known.end() ? *same : Species{};
    applySpeciesFields(m, s, true);
    if (same == known.end()) requireMaterialKeys(m, known, locOf(list[i], list));
    for (const Species& f : fresh)
      if (f.name == s.name) m.fail("name", "a name not used by another species");
    fresh.push_back(s);
  }
  scene.species = fresh;
}

std::vector<Species> SceneBuilder::knownMaterials(const std::vector<Species>& old) {
  // The species of the list being replaced (an included file's, the default list's), then the paper's
  // (steel and plastic, as scenes/defaults.yaml writes them) that it does not hold.
  std::vector<Species> known = old;
  for (const Species& p : paperDefaultScene().species)
    if (std::none_of(known.begin(), known.end(), [&](const Species& k) { return k.name == p.name; }))
      known.push_back(p);
  return known;
}

void SceneBuilder::requireMaterialKeys(const MapReader& m, const std::vector<Species>& known, const Loc& at) const {
  // A new material is never filled in from another species: it gives each of its material keys.
  std::vector<std::string> missing, all, names;
  missingMaterialKeys(speciesRow(), m.node(), "", missing);
  if (missing.empty()) return;
  missingMaterialKeys(speciesRow(), YAML::Node(), "", all);
  for (const Species& k : known) names.push_back(k.name);
  auto join = [](const std::vector<std::string>& words, const std::string& prefix, const char* last) {
    std::string text;
    for (std::size_t k = 0; k < words.size(); ++k)
      text += (k == 0 ? "" : k + 1 == words.size() ? last : ", ") + prefix + words[k];
    return text;
  };
  // The found value is clipped in messages; the missing keys, which can be many, go in the note.
  const std::string name = m.value("name").Scalar(), near = closest(name, names);
  const std::string lacks = "a new material '" + name + "' lacks " + join(missing, m.path() + ".", " and ");
  fail(at, m.path(),
       "a known material (" + join(names, "", " or ") + ") or a new material that gives " + join(all, "", " and "),
       "'" + name + "'",
       near.empty() ? lacks + " (a new material is never filled in from another species: docs/SCENES.md)"
                    : "did you mean '" + near + "'? (" + lacks + ")");
}

void SceneBuilder::applySpeciesOverride(const YAML::Node& node, size_t index) {
  MapReader m(*this, node, "species[" + std::to_string(index) + "]", keyNames(speciesRow()));
  applySpeciesFields(m, scene.species[index], false);
}

void SceneBuilder::applySpeciesName(MapReader& m, Species& s) {
  if (m.text("name", s.name) && !isSpeciesName(s.name))
    m.fail("name", "a species name of letters, digits and '_', starting with a letter");
}

void SceneBuilder::applySpeciesFields(MapReader& m, Species& s, bool plateFollowsWall) {
  readKeys(speciesRow(), m, &s, *this);
  // The plates are the same PMMA as the walls unless said otherwise (docs/MODEL.md §1.10).
  if (plateFollowsWall && m.has("wall_friction") && !m.has("plate_friction")) {
    s.plateStatic = s.wallStatic;
    s.plateDynamic = s.wallDynamic;
    for (const char* k : {".static", ".dynamic"})
      if (auto it = where.find(m.pathOf("wall_friction") + k); it != where.end())
        where[m.pathOf("plate_friction") + k] = it->second;
  }
}

void SceneBuilder::applyPairs(MapReader& m) {
  if (!m.has("pair")) return;
  MapReader p = m.sub("pair", {});
  std::vector<std::string> names;
  for (const Species& s : scene.species) names.push_back(s.name);
  std::vector<std::pair<std::string, std::string>> seen;
  for (auto it = p.node().begin(); it != p.node().end(); ++it) {
    const std::string key = it->first.Scalar();
    const size_t dash = key.find('-');
    std::string a = key.substr(0, dash), b = dash == std::string::npos ? "" : key.substr(dash + 1);
    const std::string expected = "a pair of species names 'a-b'";
    if (dash == std::string::npos || b.find('-') != std::string::npos)
      fail(locOf(it->first, it->first), p.pathOf(key), expected, "'" + key + "'");
    for (const std::string& n : {a, b})
      if (std::find(names.begin(), names.end(), n) == names.end())
        fail(locOf(it->first, it->first), p.pathOf(key), expected + " of this scene's species",
             "'" + n + "'", suggestion(n, names));
    if (b < a) std::swap(a, b);
    if (std::find(seen.begin(), seen.end(), std::make_pair(a, b)) != seen.end())
      fail(locOf(it->first, it->first), p.pathOf(key), "each pair once (either order)",
           "'" + key + "' again");
    seen.emplace_back(a, b);
    Real mu = 0.3;
    p.quantity(key, Quantity::Dimensionless, mu, Range::between(0, 10, false, false));
    pairs[{a, b}] = mu;
  }
}

void SceneBuilder::applySnapshots(MapReader& m) {
  if (!m.has("snapshots")) return;
  m.markRead("snapshots");
  if (m.value("snapshots").IsScalar()) return applySnapshotInterval(m);
  const YAML::Node list = m.value("snapshots");
  const std::string expected = "a list of times in [0, duration] or 'end', or 'every <time>'";
  if (!list.IsSequence()) m.fail("snapshots", expected);
  forget("output.snapshots");
  record("output.snapshots", m.locOf("snapshots"));
  snapshots.clear();
  snapshotEvery = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    Snapshot snap;
    if (list[i].IsScalar() && list[i].Scalar() == "end") {
      snap.end = true;
    } else {
      const Loc at = locOf(list[i], list);
      if (!list[i].IsScalar())
        fail(at, "output.snapshots[" + std::to_string(i) + "]", expected, describeFound(list[i]));
      try {
        snap.t = parseQuantity(list[i].Scalar(), Quantity::Time);
      } catch (const QuantityError& e) {
        fail(at, "output.snapshots[" + std::to_string(i) + "]", e.expected() + " or 'end'",
             "'" + list[i].Scalar() + "'", e.detail());
      }
    }
    record("output.snapshots[" + std::to_string(i) + "]", locOf(list[i], list));
    snapshots.push_back(snap);
  }
}

void SceneBuilder::applyFrameSide(MapReader& m, const std::string& key, int& side) {
  int v = side;
  if (!m.integer(key, v, INT_MIN, INT_MAX)) return;
  if (v < 16 || v > 16384 || v % 2 != 0)
    m.fail(key, "an even integer in [16, 16384]", "video encoders need even frame sizes");
  side = v;
}

}  // namespace saw::detail
