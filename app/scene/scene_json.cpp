// resolvedSceneJson: the resolved scene as JSON, each key written by its row of the key table
// (app/scene/scene_keys.cpp) in table order. Fixed key order and shortest round-trip numbers make the
// text a function of the scene alone, so its hash identifies the run's inputs.
#include "app/scene/json_text.h"
#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys.h"
#include "app/scene/scene_reader.h"

namespace saw {

namespace detail {

void writeKeys(const SceneKey& map, std::string& out, int indent, const void* owner, const Scene& s) {
  if (map.inlineJson) {
    // One line: {"a": 1, "b": 2}.
    out += "{";
    bool first = true;
    for (const SceneKey& k : map.keys) {
      if (!k.inResolvedScene) continue;
      out += (first ? "" : ", ") + json::quoted(k.name) + ": ";
      first = false;
      k.write(k, out, indent, owner, s);
    }
    out += "}";
    return;
  }
  json::Object o(out, indent);
  for (const SceneKey& k : map.keys)
    if (k.inResolvedScene) k.write(k, o.key(k.name), o.inner(), owner, s);
  o.close();
}

}  // namespace detail

std::string resolvedSceneJson(const Scene& s) {
  std::string out;
  detail::writeKeys(sceneKeys(), out, 0, &s, s);
  return out + "\n";
}

}  // namespace saw
