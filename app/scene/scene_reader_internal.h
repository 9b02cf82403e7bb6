// Internals of the scene reader shared by scene_reader.cpp (files, includes, --set, cross-checks),
// scene_keys.cpp (the key table), scene_reader_fields.cpp (the keys a table row cannot read alone) and
// their tests. Not a public interface.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/scene/scene_error.h"
#include "app/scene/units.h"
#include "sim/scene.h"

namespace saw::detail {

// Where a value was set: the file (or "--set '...'"), 1-based position (0: none), the text as
// written, and a sequence number so that a cross-check can blame the value set last.
struct Loc {
  std::string file;
  int line = 0, column = 0;
  std::string text;
  long order = 0;
};

// One source being overlaid: a scene file, or one --set override (positions are then meaningless).
struct Layer {
  std::string name;
  bool isOverride = false;
};

// An interval check with its own wording: "> 0", ">= 0", "in (0, 1]".
struct Range {
  double lo = 0, hi = 0;
  bool hasLo = false, hasHi = false, loOpen = false, hiOpen = false;
  static Range any() { return {}; }
  static Range positive() { return {0, 0, true, false, true, false}; }
  static Range nonNegative() { return {0, 0, true, false, false, false}; }
  static Range between(double lo, double hi, bool loOpen, bool hiOpen) {
    return {lo, hi, true, true, loOpen, hiOpen};
  }
  bool contains(double v) const;
  std::string text() const;  // empty for any()
};

class SceneBuilder;

// A YAML map being read as one section: checks the node is a map, rejects unknown (with "did you
// mean") and duplicate keys up front, then converts keys on request and records where each came from.
class MapReader {
 public:
  MapReader(SceneBuilder& b, const YAML::Node& node, std::string path,
            std::vector<std::string> keys);
  bool has(const std::string& key) const;
  YAML::Node value(const std::string& key) const;
  std::string pathOf(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  Loc locOf(const std::string& key) const;  // the value's position (its key's when the value is empty)

  // Each reads the key if present (leaving out unchanged otherwise) and returns whether it was.
  bool quantity(const std::string& key, Quantity q, Real& out, Range r = Range::any());
  // A quantity or one sentinel word (e.g. "rigid" -> 0).
  bool quantityOr(const std::string& key, Quantity q, Real& out, Range r, const std::string& word,
                  Real wordValue);
  bool integer(const std::string& key, long long& out, long long lo, long long hi);
  bool integer(const std::string& key, int& out, int lo, int hi);
  bool boolean(const std::string& key, bool& out);
  bool text(const std::string& key, std::string& out);
  bool colour(const std::string& key, Rgb& out);
  // One of a fixed set of words.
  template <class E>
  bool choice(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& words) {
    std::vector<std::string> names;
    for (const auto& w : words) names.push_back(w.first);
    int i = choiceIndex(key, names);
    if (i >= 0) out = words[static_cast<size_t>(i)].second;
    return i >= 0;
  }
  // A nested map section.
  MapReader sub(const std::string& key, std::vector<std::string> keys) const;
  // Marks a key as read by a reader that takes its value() itself (a list, a key read elsewhere).
  void markRead(const std::string& key) const;
  // The keys this map holds that no conversion has read (Mitsuba's Properties::unqueried()): none once
  // every row of the map's table has run, since the rows and the accepted keys are the same list.
  std::vector<std::string> unqueried() const;
  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const std::string& note = {}) const;

 private:
  int choiceIndex(const std::string& key, const std::vector<std::string>& names);
  std::string scalarOf(const std::string& key, const std::string& expected) const;
  void record(const std::string& key) const;

  SceneBuilder& b_;
  YAML::Node node_;
  std::string path_;
  std::vector<std::pair<YAML::Node, YAML::Node>> entries_;  // (key, value), document order
  mutable std::vector<std::string> read_;  // the keys read so far, for unqueried()
};

// The scene being assembled, layer by layer, with the provenance of every value.
class SceneBuilder {
 public:
  explicit SceneBuilder(std::string topName);

  Scene scene;
  // Bead-bead mu_d by unordered species-name pair (first <= second); resolved against the final
  // species list at the end, so that replacing species keeps the pairs whose names survive.
  std::map<std::pair<std::string, std::string>, Real> pairs;
  struct Snapshot {
    Real t = 0;
    bool end = false;  // "end": the solver duration, known only once every layer is applied
  };
  std::vector<Snapshot> snapshots;
  // output.snapshots: "every T": the times 0, T, 2T, ... up to the final solver duration (> 0: set).
  Real snapshotEvery = 0;
  std::map<std::string, Loc> where;
  Layer layer;

  // Overlay one parsed document (a file root or an override tree): every key of the key table but
  // include (app/scene/scene_keys.cpp).
  void applySections(const MapReader& root);
  // Overlay a map onto one existing species (the --set species[i].x / species.name.x form).
  void applySpeciesOverride(const YAML::Node& node, size_t index);
  // Cross-field checks and the derived values (pair matrix, snapshot times).
  void finalize();

  // The keys whose reading is more than one row's conversion (scene_reader_fields.cpp); the key
  // table's rows call them. Each overlays its key if the map holds it.
  void applySceneName(MapReader& m, Scene& s);
  void applyGateOpenTime(MapReader& m, Gate& g);
  void applyInitialFile(MapReader& m, InitialState& st);
  void applyInitialCheckpoint(MapReader& m, InitialState& st);
  void applyInitialTypes(MapReader& m, InitialState& st);
  void applySpeciesList(MapReader& root);
  void applySpeciesName(MapReader& m, Species& s);
  void applyPairs(MapReader& friction);
  void applySnapshots(MapReader& output);
  void applyFrameSide(MapReader& m, const std::string& key, int& side);
  void applyTrajectoryFormats(MapReader& m, Trajectory& t);
  void applyDiameterMultiple(MapReader& m, const std::string& key, Real& out);
  void applyFieldAverage(MapReader& m, FieldOutput& f);
  // A window [from, to] of two times, from < to; with toMayBeEnd, to may be 'end' (returned as -1).
  std::pair<Real, Real> readTimeWindow(MapReader& m, const std::string& key, bool toMayBeEnd);
  void applyFieldQuantities(MapReader& m, FieldOutput& f);

  // Provenance.
  Loc locOf(const YAML::Node& node, const YAML::Node& fallback) const;
  void record(const std::string& path, const Loc& loc);
  void forget(const std::string& prefix);  // drop the records of a replaced list
  // The path among candidates set last (and its Loc); the first candidate at the top file if none.
  std::pair<std::string, Loc> blame(const std::vector<std::string>& candidates) const;
  [[noreturn]] void fail(const Loc& at, const std::string& path, const std::string& expected,
                         const std::string& found, const std::string& note = {}) const;

  std::string topName;

 private:
  void applySpeciesFields(MapReader& m, Species& s, bool plateFollowsWall);
  // The materials a species list entry may name without giving its values: the replaced list's species
  // and the paper's. An entry with another name is a new material and must give every material key
  // (the key table's newMaterial rows); requireMaterialKeys names those it leaves out, at its line.
  static std::vector<Species> knownMaterials(const std::vector<Species>& old);
  void requireMaterialKeys(const MapReader& m, const std::vector<Species>& known, const Loc& at) const;
  void applySnapshotInterval(const MapReader& m);
  void expandSnapshotInterval();
  void checkFinal();

  long counter_ = 0;
};

// "'text'" for a scalar, "a map", "a list" or "nothing" otherwise.
std::string describeFound(const YAML::Node& n);
// The closest of candidates to word within a small edit distance, or empty.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);
// "did you mean 'x'?" or "known: a, b, c".
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);
// %g with a unit, e.g. "0.006 m"; and millimetres "6 mm" for geometry messages.
std::string showSi(double v, const std::string& unit);
std::string showMm(double metres);

}  // namespace saw::detail
