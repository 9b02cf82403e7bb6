// The scene reader's driver: files and includes, --set overrides and provenance. The keys are read by
// their rows in the key table (scene_keys.cpp); the checks across values are in scene_reader_checks.cpp.
#include "app/scene/scene_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/scene/scene_input.h"
#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_limits.h"
#include "app/scene/scene_reader_internal.h"
#include "render/movie_sampling.h"

namespace saw {

namespace detail {

namespace {

// The top-level keys of a scene file, from the key table ("sweep" belongs to `sawtooth sweep`, which
// app/studies/sweep_spec.cpp parses and validates; a single run accepts and ignores it).
std::vector<std::string> rootKeys() { return keyNames(sceneKeys()); }

std::pair<std::string, std::string> orderedPair(const std::string& a, const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

SceneBuilder::SceneBuilder(std::string top) : scene(paperDefaultScene()), topName(std::move(top)) {
  const auto& sp = scene.species;
  for (size_t i = 0; i < sp.size(); ++i)
    for (size_t j = i; j < sp.size(); ++j)
      pairs[orderedPair(sp[i].name, sp[j].name)] = scene.friction.pairDynamic[i][j];
  for (Real t : scene.output.snapshots) snapshots.push_back({t, false});
  layer = {topName, false};
}

Loc SceneBuilder::locOf(const YAML::Node& node, const YAML::Node& fallback) const {
  Loc l;
  l.file = layer.name;
  // An empty value has no useful mark of its own (yaml-cpp puts it after the comment): use its key.
  const bool own = node.IsDefined() && !node.IsNull() && !node.Mark().is_null();
  const YAML::Mark mark = own ? node.Mark() : fallback.Mark();
  if (!layer.isOverride && !mark.is_null()) {
    l.line = mark.line + 1;
    l.column = mark.column + 1;
  }
  if (node.IsDefined() && node.IsScalar()) l.text = node.Scalar();
  return l;
}

void SceneBuilder::record(const std::string& path, const Loc& loc) {
  Loc l = loc;
  l.order = ++counter_;
  where[path] = l;
}

void SceneBuilder::forget(const std::string& prefix) {
  for (auto it = where.begin(); it != where.end();) {
    const std::string& k = it->first;
    const bool under = k == prefix || (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0 &&
                                       (k[prefix.size()] == '[' || k[prefix.size()] == '.'));
    it = under ? where.erase(it) : std::next(it);
  }
}

std::pair<std::string, Loc> SceneBuilder::blame(const std::vector<std::string>& candidates) const {
  std::pair<std::string, Loc> best{candidates.front(), Loc{topName, 0, 0, {}, 0}};
  for (const auto& c : candidates)
    if (auto it = where.find(c); it != where.end() && it->second.order > best.second.order)
      best = {c, it->second};
  return best;
}

void SceneBuilder::fail(const Loc& at, const std::string& path, const std::string& expected,
                        const std::string& found, const std::string& note) const {
  throw SceneError(at.file, at.line, at.column, path, expected, found, note);
}

void SceneBuilder::finalize() {
  // The mu_d matrix, symmetric and sized to the final species list; unnamed pairs get 0.3.
  const size_t n = scene.species.size();
  auto& mu = scene.friction.pairDynamic;
  mu.assign(n, std::vector<Real>(n, 0.3));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (auto it = pairs.find(orderedPair(scene.species[i].name, scene.species[j].name));
          it != pairs.end())
        mu[i][j] = it->second;
  // The movie's 'auto' sampling as numbers, so that the resolved scene says what the run does.
  const Real fps = movieFrameRate(scene), slowMotion = movieSlowMotion(scene);
  scene.output.fps = fps;
  scene.output.slowMotion = slowMotion;
  expandSnapshotInterval();
  scene.output.snapshots.clear();
  for (const Snapshot& s : snapshots)
    scene.output.snapshots.push_back(s.end ? scene.solver.duration : s.t);
  checkFinal();
}

namespace {

// Reads one scene document (and, first, what it includes) into the builder.
class Loader {
 public:
  explicit Loader(SceneBuilder& b) : b_(b) {}

  void loadText(const std::string& text, const std::string& display, bool top) {
    b_.layer = {display, false};
    YAML::Node root = loadYamlDocument(text, display);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file overlays nothing
    MapReader m(b_, root, "", rootKeys());
    if (top && !m.has("name"))
      b_.fail(Loc{display, 1, 1, {}, 0}, "name", "a scene name", "nothing",
              "every scene file needs 'name:' (it names the output folder)");
    stack_.push_back(canonical(display));
    if (m.has("include")) {
      std::string inc;
      m.text("include", inc);
      const Loc at = m.locOf("include");
      namespace fs = std::filesystem;
      const fs::path path = (fs::path(display).parent_path() / inc).lexically_normal();
      const std::string key = canonical(path.string());
      if (std::find(stack_.begin(), stack_.end(), key) != stack_.end()) {
        std::string chain;
        for (const auto& s : stack_) chain += s + " -> ";
        b_.fail(at, "include", "an include that does not lead back to an including file",
                "'" + inc + "'", "cycle: " + chain + key);
      }
      if (stack_.size() > static_cast<size_t>(kMaxIncludeDepth))
        b_.fail(at, "include", "at most " + std::to_string(kMaxIncludeDepth) + " nested includes",
                "'" + inc + "' at depth " + std::to_string(stack_.size()), "see docs/LIMITS.md");
      std::string content;
      if (const std::string why = readSceneFile(path.string(), content); !why.empty())
        b_.fail(at, "include", "a readable scene file", "'" + inc + "'", path.string() + " " + why);
      loadText(content, path.string(), false);
      b_.layer = {display, false};
    }
    b_.applySections(m);
    stack_.pop_back();
  }

 private:
  static std::string canonical(const std::string& p) {
    std::error_code ec;
    auto c = std::filesystem::weakly_canonical(p, ec);
    return ec ? p : c.string();
  }

  SceneBuilder& b_;
  std::vector<std::string> stack_;
};

struct PathPart {
  std::string name;
  bool hasIndex = false;
  size_t index = 0;
};

void applyOverride(SceneBuilder& b, const std::string& text) {
  b.layer = {"--set '" + clipForMessage(text) + "'", true};
  const Loc at{b.layer.name, 0, 0, {}, 0};
  const size_t eq = text.find('=');
  if (eq == std::string::npos || trim(text.substr(0, eq)).empty())
    b.fail(at, "", "key.path=value", "'" + text + "'");
  const std::string keyText = trim(text.substr(0, eq)), valueText = trim(text.substr(eq + 1));

  // Split "species[0].wall_friction.static" into parts; only species takes an [index].
  std::vector<PathPart> parts;
  std::stringstream ss(keyText);
  for (std::string item; std::getline(ss, item, '.');) {
    PathPart p{item};
    if (size_t br = item.find('['); br != std::string::npos) {
      const std::string idx = item.substr(br + 1, item.size() - br - 2);
      if (item.back() != ']' || idx.empty() || idx.size() > 9 ||
          idx.find_first_not_of("0123456789") != std::string::npos ||
          item.compare(0, br, "species") != 0 || !parts.empty())
        b.fail(at, keyText, "a key path like 'solver.dt' or 'species[0].count'", "'" + item + "'");
      p = {"species", true, std::stoul(idx)};
    }
    if (p.name.empty()) b.fail(at, keyText, "a key path like 'solver.dt'", "'" + keyText + "'");
    parts.push_back(p);
  }

  YAML::Node value;
  try {
    checkYamlSize(valueText, b.layer.name);
    value = YAML::Load(valueText);
  } catch (const YAML::ParserException& e) {
    b.fail(at, keyText, "a YAML value", "'" + valueText + "'", e.msg);
  }
  // "#22b233" parses as a comment: take such text literally.
  if (value.IsNull() && !valueText.empty() && valueText != "~" && valueText != "null")
    value = YAML::Node(valueText);

  auto wrap = [&](size_t from) {
    YAML::Node cur = value;
    for (size_t k = parts.size(); k-- > from;) {
      YAML::Node m(YAML::NodeType::Map);
      m[parts[k].name] = cur;
      cur = m;
    }
    return cur;
  };

  // species[i].x or species.<name>.x changes one existing species; anything else is a tree overlay.
  if (parts[0].name == "species" && (parts[0].hasIndex || parts.size() >= 2)) {
    const auto& sp = b.scene.species;
    size_t index = parts[0].index, rest = 1;
    if (!parts[0].hasIndex) {
      std::vector<std::string> names;
      for (const Species& s : sp) names.push_back(s.name);
      auto it = std::find(names.begin(), names.end(), parts[1].name);
      if (it == names.end())
        b.fail(at, "species." + parts[1].name, "the name of one of this scene's species",
               "'" + parts[1].name + "'", suggestion(parts[1].name, names));
      index = static_cast<size_t>(it - names.begin());
      rest = 2;
    }
    if (index >= sp.size())
      b.fail(at, "species[" + std::to_string(index) + "]",
             "a species index in [0, " + std::to_string(sp.size() - 1) + "]",
             "'" + std::to_string(index) + "'");
    b.applySpeciesOverride(wrap(rest), index);
    return;
  }
  if (parts[0].name == "include") b.fail(at, "include", "a scene key (--set cannot include files)", "'include'");
  // The sweep block belongs to `sawtooth sweep` and `sawtooth figures`, which take sweep.seeds,
  // sweep.average_from and sweep.render from --set themselves: a single run would ignore the override.
  if (parts[0].name == "sweep")
    b.fail(at, keyText, "a key of the scene's runs (sweep.seeds, sweep.average_from and sweep.render are "
                        "overrides of `sawtooth sweep` and `sawtooth figures`)", "'" + keyText + "'");
  b.applySections(MapReader(b, wrap(0), "", rootKeys()));
}

Scene build(const std::string& text, const std::string& display,
            const std::vector<std::string>& overrides) {
  SceneBuilder b(display);
  Loader(b).loadText(text, display, true);
  for (const std::string& o : overrides) applyOverride(b, o);
  b.finalize();
  checkSceneLimits(b);
  b.scene.sourcePath = display;
  return b.scene;
}

}  // namespace

}  // namespace detail

Scene readScene(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  if (const std::string why = readSceneFile(path, text); !why.empty())
    throw SceneError(path, 0, 0, "", "a readable scene file", "'" + path + "'", "it " + why);
  return detail::build(text, path, overrides);
}

Scene readSceneFromString(const std::string& yamlText, const std::string& displayName,
                          const std::vector<std::string>& overrides) {
  return detail::build(yamlText, displayName, overrides);
}

}  // namespace saw
