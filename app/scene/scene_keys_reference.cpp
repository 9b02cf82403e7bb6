// The key reference: every row of the key table with its path and its default, the value the row's own
// writer gives for paperDefaultScene() (a species key: for a new species, Species{}, but for the material
// keys a new species must give), so the reference
// states the defaults the reader starts from and cannot drift from them.
#include "app/scene/scene_keys_reference.h"

#include <cctype>

#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys.h"

namespace saw {

namespace {

// Each key with its path and the owner of its member within the default scene.
struct Walked {
  std::string path;
  const SceneKey* key;
  int depth;
  const void* owner;
};

void walk(const SceneKey& map, const std::string& prefix, int depth, void* owner, std::vector<Walked>& out) {
  static Species freshSpecies;
  for (const SceneKey& k : map.keys) {
    const std::string path = prefix.empty() ? k.name : prefix + "." + k.name;
    out.push_back({path, &k, depth, owner});
    if (k.child) walk(k, path, depth + 1, k.child(owner), out);
    else if (!k.keys.empty() && !k.inResolvedScene) walk(k, path, depth + 1, nullptr, out);  // read elsewhere (sweep)
    else if (!k.keys.empty()) walk(k, path + "[]", depth + 1, &freshSpecies, out);  // a list of maps
  }
}

const Scene& defaultScene() {
  static const Scene s = paperDefaultScene();
  return s;
}

std::vector<Walked> walked() {
  std::vector<Walked> all;
  walk(sceneKeys(), "", 0, const_cast<Scene*>(&defaultScene()), all);
  return all;
}

// The default as a reader would write it: words and numbers bare, a number with its SI unit.
std::string defaultText(const Walked& w) {
  const SceneKey& k = *w.key;
  if (k.required) return "required";
  if (!k.inResolvedScene || k.type == "map" || k.type == "list of maps") return "";
  if (k.newMaterial) return "the material's; new material: required";
  std::string v = compactJsonValue(k, w.owner, defaultScene());
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return v == "\"\"" ? "\"\"" : v.substr(1, v.size() - 2);
  const bool isNumber = !v.empty() && (std::isdigit(static_cast<unsigned char>(v[0])) || v[0] == '-');
  return isNumber && !k.unit.empty() ? v + " " + k.unit : v;
}

// "> 0", "one of a, b", "or 'rigid'" in one cell.
std::string allowedText(const SceneKey& k) {
  std::string s = k.range;
  if (k.type == "one of") return wordList(k.words);
  if (k.type == "list of words") return "each " + wordList(k.words);
  for (const std::string& w : k.words) s += (s.empty() ? "" : "; ") + std::string("or '") + w + "'";
  return s;
}

std::string typeText(const SceneKey& k) {
  std::string t = k.type;
  for (const char* article : {"a ", "an "})
    if (t.rfind(article, 0) == 0) t = t.substr(std::string(article).size());
  return t == "one of" ? "word" : t;
}

// "the cell" -> "The cell."
std::string sentence(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s + ".";
}

std::string cell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

}  // namespace

std::vector<SceneKeyPath> sceneKeyPaths() {
  std::vector<SceneKeyPath> paths;
  for (const Walked& w : walked()) paths.push_back({w.path, w.key, w.depth});
  return paths;
}

std::string compactJsonValue(const SceneKey& key, const void* owner, const Scene& s) {
  std::string text;
  key.write(key, text, 0, owner, s);
  // One line: a nested object's line breaks and indentation become single spaces.
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n') {
      out += text[i];
      continue;
    }
    while (i + 1 < text.size() && text[i + 1] == ' ') ++i;
    if (out.back() != '{' && out.back() != '[' && i + 1 < text.size() && text[i + 1] != '}' && text[i + 1] != ']')
      out += ' ';
  }
  return out;
}

std::string sceneKeysMarkdown() {
  std::string md =
      "# Scene keys\n\n"
      "Every key of a scene file, generated from the reader's own key table by `sawtooth keys --markdown`\n"
      "(a test fails when this file differs from it). A quantity may be written with a unit (`6 mm`,\n"
      "`15 Hz`, `7.714 g/cm3`, `2 g/s`, `216 GPa`, `9.81 m/s2`); a plain number is SI, and the *unit* column\n"
      "names the SI unit. *Default* is the value a scene starts from when it sets nothing. A species named\n"
      "like a known material (the paper's steel and plastic, whose values `scenes/defaults.yaml` writes, or a\n"
      "species of the list it replaces, e.g. an included file's) starts from that material; any other name is a\n"
      "new material, which must give every key whose default reads \"new material: required\" (density,\n"
      "Young's modulus, Poisson's ratio, restitution, wall friction): a missing one is an error naming it and\n"
      "the species' line, never a value taken from another species. A new material's other keys take the\n"
      "defaults shown, its plate friction its own wall friction, its pairs with other species `friction.pair`'s\n"
      "0.3. The observables q and dx_cm compare the densest species (heavy) with the least dense (light):\n"
      "with one species, or two that share the largest or the smallest density, both are undefined, the\n"
      "run writes them as NaN, and `check` and `run` warn. The resolved scene in `run.json` writes every\n"
      "key in this order.\n"
      "Values that involve more than one key (the gap against the diameters, gates inside the wall, room for\n"
      "the beads) are checked once the whole scene is read; see docs/LIMITS.md for the size limits.\n";
  for (const Walked& w : walked()) {
    const SceneKey& k = *w.key;
    if (w.depth == 0) {
      md += "\n## `" + w.path + "`\n\n" + sentence(k.meaning) + "\n";
      if (k.keys.empty()) {
        md += "\n| type | default |\n|---|---|\n| " + cell(typeText(k)) + " | " +
              cell(defaultText(w)) + " |\n";
        continue;
      }
      md += "\n| key | type | unit | allowed | default | meaning |\n|---|---|---|---|---|---|\n";
      continue;
    }
    md += "| `" + w.path + "` | " + cell(typeText(k)) + " | " + cell(k.unit) + " | " + cell(allowedText(k)) +
          " | " + cell(defaultText(w)) + " | " + cell(k.meaning) + " |\n";
  }
  return md;
}

namespace {

// Every key of a table read elsewhere, depth first: a map's keys under "map.key", a list's under "list[].key",
// those of each entry of a map by name under "map.<name>.key".
void walkInput(const SceneKey& map, const std::string& prefix, std::vector<std::pair<std::string, const SceneKey*>>& out) {
  for (const SceneKey& k : map.keys) {
    const std::string path = prefix.empty() ? k.name : prefix + "." + k.name;
    out.emplace_back(path, &k);
    // A list's entries under "list[]"; a map by name (type "map by stem") under "map.<stem>".
    const bool byName = k.type.rfind("map by ", 0) == 0;
    if (!k.keys.empty())
      walkInput(k, k.type.rfind("list", 0) == 0 ? path + "[]" : byName ? path + ".<" + k.type.substr(7) + ">" : path, out);
  }
}

}  // namespace

std::string inputKeysMarkdown(const SceneKey& root, const std::string& title, const std::string& intro) {
  std::vector<std::pair<std::string, const SceneKey*>> keys;
  walkInput(root, "", keys);
  std::string md = "# " + title + "\n\n" + intro + "\n\n| key | type | allowed | meaning |\n|---|---|---|---|\n";
  for (const auto& [path, k] : keys)
    md += "| `" + path + "` | " + cell(typeText(*k)) + " | " + cell(allowedText(*k)) + " | " + cell(k->meaning) + " |\n";
  return md;
}

std::string inputKeysText(const SceneKey& root) {
  std::vector<std::pair<std::string, const SceneKey*>> keys;
  walkInput(root, "", keys);
  std::string s = "path\ttype\tallowed\n";
  for (const auto& [path, k] : keys) s += path + "\t" + typeText(*k) + "\t" + allowedText(*k) + "\n";
  return s;
}

std::string sceneKeysText() {
  std::string s = "path\tmember\ttype\tunit\tallowed\tdefault\n";
  for (const Walked& w : walked()) {
    const SceneKey& k = *w.key;
    s += w.path + "\t" + k.member + "\t" + typeText(k) + "\t" + k.unit + "\t" + allowedText(k) + "\t" +
         defaultText(w) + "\n";
  }
  return s;
}

}  // namespace saw
