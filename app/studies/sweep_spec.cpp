#include "app/studies/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <sstream>

#include "app/scene/scene_input.h"
#include "app/scene/scene_reader.h"
#include "app/scene/units.h"

namespace saw {
namespace {

const char* kSweepKeys = "one of vary, seeds, average_from, render, set, quick";

std::string readText(const std::string& path) {
  std::string text;
  if (const std::string why = readSceneFile(path, text); !why.empty())
    throw SceneError(path, 0, 0, "", "a readable scene file", "'" + path + "'", "it " + why);
  return text;
}

// The text with the top-level `sweep:` block replaced by empty lines, so that line numbers stay.
std::string blankSweepBlock(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  bool inBlock = false;
  while (std::getline(in, line)) {
    const bool topLevel = !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
    if (topLevel) inBlock = line.rfind("sweep", 0) == 0 && line.find_first_not_of(" \t", 5) != std::string::npos &&
                            line[line.find_first_not_of(" \t", 5)] == ':';
    if (!inBlock) out += line;
    out += '\n';
  }
  return out;
}

std::string nodeText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

int lineOf(const YAML::Node& n) { return n.Mark().line + 1; }
int columnOf(const YAML::Node& n) { return n.Mark().column + 1; }

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& expected,
                         const std::string& found, const std::string& note = {}) const {
    throw SceneError(file, at ? lineOf(at) : 0, at ? columnOf(at) : 0, key, expected, found, note);
  }
};

std::vector<std::uint64_t> parseSeeds(const Ctx& c, const YAML::Node& n, const std::string& key) {
  std::vector<std::uint64_t> seeds;
  auto asSeed = [&](const YAML::Node& s) -> std::uint64_t {
    const std::string t = s.IsScalar() ? s.Scalar() : nodeText(s);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (!s.IsScalar() || t.empty() || t.find_first_not_of("0123456789") != std::string::npos ||
        ec != std::errc() || end != t.data() + t.size())
      c.fail(s, key, "a non-negative integer seed (at most 2^64 - 1)", "'" + t + "'");
    return v;
  };
  if (n.IsSequence()) {
    if (n.size() == 0) c.fail(n, key, "a non-empty list of seeds or a count N (seeds 1..N)", "an empty list");
    for (const YAML::Node& s : n) seeds.push_back(asSeed(s));
  } else {
    const std::uint64_t count = asSeed(n);
    if (count < 1 || count > 100000) c.fail(n, key, "a seed count N >= 1 (seeds 1..N)", "'" + n.Scalar() + "'");
    for (std::uint64_t s = 1; s <= count; ++s) seeds.push_back(s);
  }
  return seeds;
}

double parseTime(const Ctx& c, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) c.fail(n, key, "a time >= 0 (e.g. '5 s')", nodeText(n));
  try {
    const double t = parseQuantity(n.Scalar(), Quantity::Time);
    if (t < 0) c.fail(n, key, "a time >= 0", "'" + n.Scalar() + "'");
    return t;
  } catch (const QuantityError& e) {
    c.fail(n, key, e.expected(), "'" + n.Scalar() + "'", e.detail());
  }
}

std::vector<std::string> parseSetList(const Ctx& c, const YAML::Node& n, const std::string& key) {
  std::vector<std::string> out;
  if (!n.IsSequence()) c.fail(n, key, "a list of 'key.path=value' overrides", nodeText(n));
  for (const YAML::Node& s : n) {
    if (!s.IsScalar() || s.Scalar().find('=') == std::string::npos)
      c.fail(s, key, "an override 'key.path=value'", "'" + nodeText(s) + "'");
    out.push_back(s.Scalar());
  }
  return out;
}

std::vector<SweepAxis> parseVary(const Ctx& c, const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) c.fail(n, key, "a map from key path to a list of values", nodeText(n));
  std::vector<SweepAxis> axes;
  for (auto it = n.begin(); it != n.end(); ++it) {
    SweepAxis a;
    a.name = it->first.Scalar();
    a.line = lineOf(it->first);
    const std::string k = key + "." + a.name;
    YAML::Node values = it->second;
    if (it->second.IsMap()) {
      // Linked form: several keys take the same value.
      for (auto jt = it->second.begin(); jt != it->second.end(); ++jt) {
        const std::string sub = jt->first.Scalar();
        if (sub != "keys" && sub != "values")
          c.fail(jt->first, k + "." + sub, "one of keys, values", "'" + sub + "'");
      }
      const YAML::Node keys = it->second["keys"];
      values = it->second["values"];
      if (!keys || !keys.IsSequence() || keys.size() == 0)
        c.fail(keys ? keys : it->first, k + ".keys", "a non-empty list of key paths", keys ? nodeText(keys) : "nothing");
      for (const YAML::Node& kk : keys) a.keys.push_back(kk.Scalar());
      if (!values) c.fail(it->first, k + ".values", "a non-empty list of values", "nothing");
    } else {
      a.keys = {a.name};
    }
    if (!values.IsSequence()) c.fail(values, k, "a list of values", "'" + nodeText(values) + "'");
    if (values.size() == 0) c.fail(values, k, "a non-empty list of values", "an empty list");
    for (const YAML::Node& v : values) a.values.push_back(nodeText(v));
    axes.push_back(std::move(a));
  }
  return axes;
}

// Apply one sweep (or sweep.quick) map onto spec.
void parseBlock(const Ctx& c, const YAML::Node& block, const std::string& key, SweepSpec& spec,
                std::vector<std::string>& sets, bool allowQuick, YAML::Node* quick) {
  if (!block.IsMap()) c.fail(block, key, "a map (" + std::string(kSweepKeys) + ")", "'" + nodeText(block) + "'");
  for (auto it = block.begin(); it != block.end(); ++it) {
    const std::string k = it->first.Scalar();
    const std::string path = key + "." + k;
    if (k == "vary") spec.axes = parseVary(c, it->second, path);
    else if (k == "seeds") spec.seeds = parseSeeds(c, it->second, path);
    else if (k == "average_from") spec.averageFrom = parseTime(c, it->second, path);
    else if (k == "set") {
      const auto s = parseSetList(c, it->second, path);
      sets.insert(sets.end(), s.begin(), s.end());
    } else if (k == "render") {
      if (!it->second.IsScalar() || (it->second.Scalar() != "true" && it->second.Scalar() != "false"))
        c.fail(it->second, path, "true or false", "'" + nodeText(it->second) + "'");
      spec.render = it->second.Scalar() == "true";
    } else if (k == "quick" && allowQuick) {
      *quick = it->second;
    } else {
      c.fail(it->first, path, allowQuick ? kSweepKeys : "one of vary, seeds, average_from, render, set",
             "'" + k + "'");
    }
  }
}

}  // namespace

std::string sweepFolderPart(const std::string& name, const std::string& value) {
  std::string s = name + "=" + value;
  for (char& ch : s) {
    const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '.' ||
                    ch == '_' || ch == '=' || ch == '+' || ch == '-';
    if (!ok) ch = '_';
  }
  return s;
}

SweepSpec readSweepSpec(const std::string& scenePath, const std::vector<std::string>& extraOverrides, bool quick) {
  return readSweepSpecFromString(readText(scenePath), scenePath, extraOverrides, quick);
}

SweepSpec readSweepSpecFromString(const std::string& text, const std::string& displayName,
                                  const std::vector<std::string>& extraOverrides, bool quick) {
  const Ctx c{displayName};
  SweepSpec spec;
  spec.scenePath = displayName;
  spec.sceneText = blankSweepBlock(text);
  YAML::Node root = loadYamlDocument(text, displayName);
  std::vector<std::string> sets;
  if (root.IsMap() && root["sweep"]) {
    spec.hasSweepBlock = true;
    YAML::Node quickNode;
    parseBlock(c, root["sweep"], "sweep", spec, sets, true, &quickNode);
    if (quick && quickNode) parseBlock(c, quickNode, "sweep.quick", spec, sets, false, nullptr);
  }
  // The command line's sweep.* overrides change the sweep block, after it and its quick: block; every
  // other override goes to the scene of every run.
  std::vector<std::string> sceneOverrides;
  for (const std::string& o : extraOverrides) {
    const std::size_t eq = o.find('=');
    const std::string key = eq == std::string::npos ? o : o.substr(0, eq);
    if (eq == std::string::npos || key.rfind("sweep.", 0) != 0) {
      sceneOverrides.push_back(o);  // the scene reader names a malformed one
      continue;
    }
    const Ctx set{"--set '" + o + "'"};
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      set.fail(YAML::Node(), key, "a YAML value", "'" + o.substr(eq + 1) + "'", e.msg);
    }
    const std::string sub = key.substr(std::string("sweep.").size());
    if (sub != "seeds" && sub != "average_from" && sub != "render")
      set.fail(YAML::Node(), key, "sweep.seeds, sweep.average_from or sweep.render (the axes and sets of a "
                                  "sweep are edited in its scene file)", "'" + key + "'");
    // The same reading as the file's block: one key of it, given on the command line.
    YAML::Node block(YAML::NodeType::Map);
    block[sub] = value;
    parseBlock(set, block, "sweep", spec, sets, false, nullptr);
  }
  spec.overrides = sceneOverrides;
  spec.overrides.insert(spec.overrides.end(), sets.begin(), sets.end());

  // The scene itself, with the command line's and the sweep's overrides: its species name species[*].
  const Scene base = readSceneFromString(spec.sceneText, displayName, spec.overrides);
  for (SweepAxis& a : spec.axes) {
    std::vector<std::string> keys;
    for (const std::string& k : a.keys) {
      if (k.rfind("species[*]", 0) == 0) {
        for (std::size_t i = 0; i < base.species.size(); ++i)
          keys.push_back("species[" + std::to_string(i) + "]" + k.substr(10));
      } else {
        keys.push_back(k);
      }
    }
    a.keys = keys;
  }
  // Every value of every axis must be accepted by the scene reader, before anything runs.
  for (const SweepAxis& a : spec.axes) {
    for (const std::string& v : a.values) {
      std::vector<std::string> o = spec.overrides;
      for (const std::string& k : a.keys) o.push_back(k + "=" + v);
      try {
        (void)readSceneFromString(spec.sceneText, displayName, o);
      } catch (const SceneError& e) {
        throw SceneError(displayName, a.line, 1, "sweep.vary." + a.name, "a value the scene accepts", "'" + v + "'",
                         e.what());
      }
    }
  }
  return spec;
}

std::vector<SweepRun> expandSweep(const SweepSpec& spec) {
  std::vector<SweepRun> runs;
  std::vector<std::size_t> idx(spec.axes.size(), 0);
  while (true) {
    for (std::uint64_t seed : spec.seeds) {
      SweepRun r;
      r.seed = seed;
      r.overrides = spec.overrides;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const std::string& v = spec.axes[a].values[idx[a]];
        r.axisValues.push_back(v);
        for (const std::string& k : spec.axes[a].keys) r.overrides.push_back(k + "=" + v);
        r.folder += sweepFolderPart(spec.axes[a].name, v) + "_";
      }
      r.folder += "seed" + std::to_string(seed);
      r.overrides.push_back("solver.seed=" + std::to_string(seed));
      runs.push_back(std::move(r));
    }
    // Odometer over the axes, last axis fastest.
    std::size_t a = spec.axes.size();
    while (a > 0) {
      --a;
      if (++idx[a] < spec.axes[a].values.size()) break;
      idx[a] = 0;
      if (a == 0) return runs;
    }
    if (spec.axes.empty()) return runs;
  }
}

}  // namespace saw
