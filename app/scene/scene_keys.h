// The table of scene keys: one row per YAML key, declared once (app/scene/scene_keys.cpp). The reader
// converts and checks each key with its row, the resolved-scene JSON writes each key with its row, the
// check of scenes/defaults.yaml walks the rows, and `sawtooth keys --markdown` prints them as
// docs/SCENES.md. A new key is one row there (plus its Scene member in sim/scene.h).
#pragma once

#include <functional>
#include <string>
#include <typeindex>
#include <vector>

#include "sim/scene.h"

namespace saw {

namespace detail {
class MapReader;
class SceneBuilder;
}  // namespace detail

struct SceneKey {
  // What the row says about the key (the reference's columns).
  std::string name;                // the key in its map: "youngs"
  std::string member;              // the Scene member it sets: "Container::wallYoungs"
  std::string type;                // "length", "integer", "true or false", "one of", "map", ...
  std::string unit;                // the SI unit of the number in the resolved scene; empty if none
  std::string range;               // "> 0", "in [1, 1000]"; empty if any value of the type
  std::vector<std::string> words;  // sentinel words ("rigid", "never") or, for "one of", the choices
  std::string meaning;             // one line
  std::vector<SceneKey> keys;      // a map's keys, a list's entry keys: reader, JSON and reference order
  bool inResolvedScene = true;     // false: read by another part ('include', 'sweep'), never written
  bool required = false;           // the file (a list entry) must set it: no default
  bool newMaterial = false;        // a species of a new material (not a known one) must set it
  bool inlineJson = false;         // a map written on one line ({"corner": ..., "size": ...})

  // What the row does. owner points to the struct of type `owner` that holds the key's member; a map's
  // keys take the struct that `child` returns, of type `childOwner`.
  std::type_index owner = typeid(void);
  std::type_index childOwner = typeid(void);
  // Overlays the key onto owner if the map holds it; checks what involves this value alone.
  std::function<void(const SceneKey& self, detail::MapReader& m, void* owner, detail::SceneBuilder& b)> read;
  // Appends the key's JSON value for the line at `indent` spaces (a nested map closes at that indent).
  std::function<void(const SceneKey& self, std::string& out, int indent, const void* owner, const Scene& s)>
      write;
  std::function<void*(void* owner)> child;
};

// The scene file's top-level map: its keys are the sections, in the resolved scene's order.
const SceneKey& sceneKeys();

// Every key with its path ("container.wall.youngs", "species[].count"), depth first in table order.
struct SceneKeyPath {
  std::string path;
  const SceneKey* key;
  int depth;  // 0 for a top-level key
};
std::vector<SceneKeyPath> sceneKeyPaths();

// The key's value in scene s as the resolved scene writes it, on one line (a map's on one line too).
// owner: the struct the key's member is in, within s.
std::string compactJsonValue(const SceneKey& key, const void* owner, const Scene& s);

}  // namespace saw
