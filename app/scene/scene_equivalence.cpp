#include "app/scene/scene_equivalence.h"

#include <cctype>
#include <string>

#include "app/scene/scene_reader.h"

namespace saw {
namespace {

using Json = nlohmann::ordered_json;

// The default scene's value at `path` of the planned scene, or null where the default has no such key.
const Json* defaultAt(const Json& defaults, const std::vector<std::string>& path) {
  const Json* at = &defaults;
  for (const std::string& key : path) {
    if (at->is_object()) {
      const auto it = at->find(key);
      if (it == at->end()) return nullptr;
      at = &*it;
    } else if (at->is_array()) {
      const std::size_t i = std::stoul(key);
      if (i >= at->size()) return nullptr;
      at = &(*at)[i];
    } else {
      return nullptr;
    }
  }
  return at;
}

std::string pathText(const std::vector<std::string>& path) {
  std::string s;
  for (const std::string& k : path) s += (s.empty() || std::isdigit(static_cast<unsigned char>(k[0])) ? "" : ".") +
                                         (std::isdigit(static_cast<unsigned char>(k[0])) ? "[" + k + "]" : k);
  return s;
}

void compare(const Json& rec, const Json& plan, const Json& defaults, std::vector<std::string>& path,
             SceneComparison& out) {
  if (!out.difference.empty()) return;
  if (rec.is_object() && plan.is_object()) {
    for (const auto& [key, value] : rec.items()) {
      path.push_back(key);
      const auto p = plan.find(key);
      if (p == plan.end()) out.difference = pathText(path) + ": recorded " + value.dump() + ", not in the planned scene";
      else compare(value, *p, defaults, path, out);
      path.pop_back();
      if (!out.difference.empty()) return;
    }
    for (const auto& [key, value] : plan.items()) {
      if (rec.contains(key)) continue;
      path.push_back(key);
      const Json* d = defaultAt(defaults, path);
      if (!d || *d != value)
        out.difference = pathText(path) + ": planned " + value.dump() + ", a key the recorded scene lacks and not at its default";
      else
        out.added.push_back(pathText(path));
      path.pop_back();
      if (!out.difference.empty()) return;
    }
    return;
  }
  if (rec.is_array() && plan.is_array() && rec.size() == plan.size()) {
    for (std::size_t i = 0; i < rec.size() && out.difference.empty(); ++i) {
      path.push_back(std::to_string(i));
      compare(rec[i], plan[i], defaults, path, out);
      path.pop_back();
    }
    return;
  }
  if (rec != plan) out.difference = pathText(path) + ": recorded " + rec.dump() + ", planned " + plan.dump();
}

}  // namespace

Json seriesSceneJson(const std::string& resolvedSceneText) {
  Json s = Json::parse(resolvedSceneText);
  if (s.contains("output")) {
    Json kept = Json::object();
    for (const char* key : {"sample_interval", "exit_window"})
      if (s["output"].contains(key)) kept[key] = s["output"][key];
    s["output"] = kept;
  }
  return s;
}

SceneComparison compareRecordedScene(const Json& recorded, const Json& planned) {
  static const Json defaults = seriesSceneJson(resolvedSceneJson(paperDefaultScene()));
  SceneComparison out;
  std::vector<std::string> path;
  compare(recorded, planned, defaults, path, out);
  return out;
}

}  // namespace saw
