#include "app/scene/sweep_block.h"

#include <charconv>
#include <tuple>

#include "app/scene/scene_input.h"
#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys.h"
#include "app/scene/scene_reader_internal.h"

namespace saw {
namespace {

using detail::MapReader;
using detail::SceneBuilder;

// The value as written: a scalar's text, a list's or map's flow form ("[0, 0.1]").
std::string nodeText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// A failure at one node of a list or map under key (the MapReader's own fail names the key's value).
[[noreturn]] void failAt(const SceneBuilder& b, const YAML::Node& at, const YAML::Node& fallback,
                         const std::string& path, const std::string& expected, const std::string& found) {
  b.fail(b.locOf(at, fallback), path, expected, found);
}

std::uint64_t seedOf(const SceneBuilder& b, const YAML::Node& s, const YAML::Node& fallback, const std::string& path) {
  const std::string t = nodeText(s);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (!s.IsScalar() || t.empty() || t.find_first_not_of("0123456789") != std::string::npos || ec != std::errc() ||
      end != t.data() + t.size())
    failAt(b, s, fallback, path, "a non-negative integer seed (at most 2^64 - 1)", "'" + t + "'");
  return v;
}

// seeds: a list of seeds, or a count N (the seeds 1..N).
void readSeeds(MapReader& m, SweepBlock& block, SceneBuilder& b) {
  if (!m.has("seeds")) return;
  const YAML::Node n = m.value("seeds");
  m.markRead("seeds");
  const std::string path = m.pathOf("seeds");
  std::vector<std::uint64_t> seeds;
  if (n.IsSequence()) {
    if (n.size() == 0) m.fail("seeds", "a non-empty list of seeds or a count N (seeds 1..N)");
    for (const YAML::Node& s : n) seeds.push_back(seedOf(b, s, n, path));
  } else {
    const std::uint64_t count = seedOf(b, n, n, path);
    if (count < 1 || count > 100000) m.fail("seeds", "a seed count N in [1, 100000] (seeds 1..N)");
    for (std::uint64_t s = 1; s <= count; ++s) seeds.push_back(s);
  }
  block.seeds = std::move(seeds);
}

// set: overrides 'key.path=value' for every run.
void readSets(MapReader& m, SweepBlock& block, SceneBuilder& b) {
  if (!m.has("set")) return;
  const YAML::Node n = m.value("set");
  m.markRead("set");
  if (!n.IsSequence()) m.fail("set", "a list of 'key.path=value' overrides");
  for (const YAML::Node& s : n) {
    if (!s.IsScalar() || s.Scalar().find('=') == std::string::npos)
      failAt(b, s, n, m.pathOf("set"), "an override 'key.path=value'", "'" + nodeText(s) + "'");
    block.sets.push_back(s.Scalar());
  }
}

// One axis of vary: a list of values, or the linked form {keys: [...], values: [...]}.
SweepAxis readAxis(MapReader& vary, const std::string& name, SceneBuilder& b) {
  SweepAxis a;
  a.name = name;
  a.line = vary.locOf(name).line;
  YAML::Node values = vary.value(name);
  vary.markRead(name);
  if (values.IsMap()) {
    MapReader linked = vary.sub(name, {"keys", "values"});
    const YAML::Node keys = linked.value("keys");
    linked.markRead("keys");
    if (!keys.IsSequence() || keys.size() == 0) linked.fail("keys", "a non-empty list of key paths");
    for (const YAML::Node& k : keys) {
      if (!k.IsScalar()) failAt(b, k, keys, linked.pathOf("keys"), "a key path", detail::describeFound(k));
      a.keys.push_back(k.Scalar());
    }
    if (!linked.has("values")) linked.fail("values", "a non-empty list of values");
    values = linked.value("values");
    linked.markRead("values");
  } else {
    a.keys = {a.name};
  }
  const std::string path = vary.pathOf(name);
  if (!values.IsSequence()) failAt(b, values, values, path, "a list of values", "'" + nodeText(values) + "'");
  if (values.size() == 0) failAt(b, values, values, path, "a non-empty list of values", "an empty list");
  for (const YAML::Node& v : values) a.values.push_back(nodeText(v));
  return a;
}

// vary: key path (or axis name) -> values, in the file's order (the first axis varies slowest).
void readVary(MapReader& m, SweepBlock& block, SceneBuilder& b) {
  if (!m.has("vary")) return;
  MapReader vary = m.sub("vary", {});
  m.markRead("vary");
  block.axes.clear();
  for (auto it = vary.node().begin(); it != vary.node().end(); ++it)
    block.axes.push_back(readAxis(vary, it->first.Scalar(), b));
}

// early_window: [from, to], two times, both inside the runs (sweep_spec checks the end against the duration).
void readEarlyWindow(MapReader& m, SweepBlock& block, SceneBuilder& b) {
  if (!m.has("early_window")) return;
  std::tie(block.earlyFrom, block.earlyTo) = b.readTimeWindow(m, "early_window", false);
  const detail::Loc at = m.locOf("early_window");
  block.earlyWindowLine = at.line;
  block.earlyWindowColumn = at.column;
}

SceneKey sweepRow(const char* name, const char* type, const char* meaning,
                  void (*read)(MapReader&, SweepBlock&, SceneBuilder&)) {
  return detail::customKey<SweepBlock>(name, "", type, meaning, read,
                                       [](std::string&, int, const SweepBlock&, const Scene&) {});
}

// Every key of the map but quick; quick takes the same keys.
std::vector<SceneKey> blockRows() {
  using namespace detail;
  return {
      sweepRow("vary", "map",
               "the varied keys: a key path and its list of values, or a name with keys: [paths] (species[*] for "
               "every species) and values: [...]; the runs are every combination, the first key slowest",
               readVary),
      sweepRow("seeds", "list or count", "the seeds of each parameter point: a list, or a count N for 1..N", readSeeds),
      quantityKey<SweepBlock>("average_from", &SweepBlock::averageFrom, "", Quantity::Time, Range::nonNegative(),
                              "the start of the <q>_t window (to the end of each run)"),
      sweepRow("early_window", "[time, time]",
               "a second, earlier <q>_t window [from, to] inside each run, whose numbers and verdicts `sawtooth "
               "figures` shows beside the main window's (none by default)",
               readEarlyWindow),
      booleanKey<SweepBlock>("render", &SweepBlock::render, "",
                             "the runs render their snapshots and movie (false: --no-render)"),
      sweepRow("set", "list of overrides", "'key.path=value' overrides applied to every run", readSets),
  };
}

// quick: the same keys, applied over the block with --quick; read (and checked) in any case.
void readQuick(MapReader& m, SweepBlock& block, SceneBuilder& b) {
  if (!m.has("quick")) return;
  const SceneKey& quickRow = *detail::findKey(sweepBlockKeys(), "quick");
  MapReader sub = m.sub("quick", detail::keyNames(quickRow));
  m.markRead("quick");
  SweepBlock checkedOnly = block;
  SweepBlock& into = block.applyQuick ? block : checkedOnly;
  detail::readKeys(quickRow, sub, &into, b);
}

SceneKey buildSweepTable() {
  SceneKey root = detail::keyRow<Scene>("sweep", "", "map", "the parameter study of `sawtooth sweep`; a single run ignores it");
  root.inResolvedScene = false;
  root.childOwner = typeid(SweepBlock);
  root.keys = blockRows();
  SceneKey quick = sweepRow("quick", "map", "the same keys (but quick), applied over these with `sweep --quick`", readQuick);
  quick.keys = blockRows();
  quick.childOwner = typeid(SweepBlock);
  root.keys.push_back(std::move(quick));
  for (SceneKey* level : {&root, &root.keys.back()})
    for (SceneKey& k : level->keys) k.inResolvedScene = false;
  // A scene run reads past the block; `sawtooth sweep` reads it with readSweepBlock.
  root.read = [](const SceneKey& self, MapReader& m, void*, SceneBuilder&) { m.markRead(self.name); };
  return root;
}

// Reads the map node (the file's block, or one override's) onto block with the table's rows.
void readBlockNode(SceneBuilder& b, const YAML::Node& node, SweepBlock& block) {
  MapReader m(b, node, "sweep", detail::keyNames(sweepBlockKeys()));
  detail::readKeys(sweepBlockKeys(), m, &block, b);
}

}  // namespace

const SceneKey& sweepBlockKeys() {
  static const SceneKey table = buildSweepTable();
  return table;
}

bool readSweepBlock(const std::string& text, const std::string& displayName, SweepBlock& block) {
  const YAML::Node root = loadYamlDocument(text, displayName);
  if (!root.IsMap() || !root["sweep"]) return false;
  SceneBuilder b(displayName);
  readBlockNode(b, root["sweep"], block);
  return true;
}

void applySweepOverride(const std::string& override, SweepBlock& block) {
  SceneBuilder b("--set '" + override + "'");
  b.layer.isOverride = true;
  detail::Loc at;  // an override has no line
  at.file = b.layer.name;
  const std::size_t eq = override.find('=');
  const std::string key = override.substr(0, eq);
  const std::string sub = key.substr(std::string("sweep.").size());
  if (eq == std::string::npos || (sub != "seeds" && sub != "average_from" && sub != "render"))
    b.fail(at, key,
           "sweep.seeds, sweep.average_from or sweep.render (the axes and sets of a sweep are edited in its scene file)",
           "'" + key + "'");
  YAML::Node value;
  try {
    value = YAML::Load(override.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    b.fail(at, key, "a YAML value", "'" + override.substr(eq + 1) + "'", e.msg);
  }
  // The same reading as the file's block: one key of it, given on the command line.
  YAML::Node map(YAML::NodeType::Map);
  map[sub] = value;
  readBlockNode(b, map, block);
}

}  // namespace saw
