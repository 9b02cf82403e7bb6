// The output keys that schedule frames by an interval: output.snapshots as "every T" and the
// output.trajectory.formats list (formats for ParaView and OVITO).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "app/scene/enum_names.h"
#include "app/scene/interval_times.h"
#include "app/scene/scene_limits.h"
#include "app/scene/scene_reader_internal.h"

namespace saw::detail {

void SceneBuilder::applySnapshotInterval(const MapReader& m) {
  const std::string expected = "'every <time>' (e.g. 'every 0.01 s') or a list of times";
  const Loc at = m.locOf("snapshots");
  const std::string text = m.value("snapshots").Scalar();
  const std::string word = "every";
  if (text.compare(0, word.size(), word) != 0 || text.size() == word.size() ||
      (text[word.size()] != ' ' && text[word.size()] != '\t')) {
    const std::string first = text.substr(0, text.find(' '));
    fail(at, "output.snapshots", expected, "'" + text + "'",
         editDistance(first, word) <= 2 ? "did you mean 'every'?" : "");
  }
  Real every = 0;
  try {
    every = parseQuantity(text.substr(word.size() + 1), Quantity::Time);
  } catch (const QuantityError& e) {
    fail(at, "output.snapshots", "'every' followed by " + e.expected(), "'" + text + "'", e.detail());
  }
  if (!(every > 0)) fail(at, "output.snapshots", "'every' followed by a time > 0", "'" + text + "'");
  forget("output.snapshots");
  record("output.snapshots", at);
  snapshots.clear();
  snapshotEvery = every;
}

void SceneBuilder::expandSnapshotInterval() {
  if (snapshotEvery <= 0) return;
  const Real duration = scene.solver.duration;
  const double count = static_cast<double>(intervalTimesCount(duration, snapshotEvery));
  if (count > kMaxSnapshots) {
    auto [path, at] = blame({"output.snapshots", "solver.duration"});
    fail(at, path, "at most 1e5 snapshot times (duration / interval + 1)", showSi(count, "times"));
  }
  snapshots.clear();
  for (long k = 0; k < static_cast<long>(count); ++k)
    snapshots.push_back({std::min(static_cast<Real>(k) * snapshotEvery, duration), false});
}

void SceneBuilder::applyTrajectoryFormats(MapReader& m, Trajectory& t) {
  if (!m.has("formats")) return;
  m.markRead("formats");
  const YAML::Node list = m.value("formats");
  const std::vector<std::string> names = wordsOf<TrajectoryFormat>();
  const std::string each = wordList(names);
  const std::string expected = "a list of formats, each " + each + " ([] for none)";
  if (!list.IsSequence()) m.fail("formats", expected);
  forget("output.trajectory.formats");
  record("output.trajectory.formats", m.locOf("formats"));
  t.formats.clear();
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "output.trajectory.formats[" + std::to_string(i) + "]";
    const Loc at = locOf(list[i], list);
    if (!list[i].IsScalar()) fail(at, path, each, describeFound(list[i]));
    const std::string& s = list[i].Scalar();
    const std::optional<TrajectoryFormat> format = parse<TrajectoryFormat>(s);
    if (!format) fail(at, path, each, "'" + s + "'", suggestion(s, names));
    for (TrajectoryFormat f : t.formats)
      if (f == *format) fail(at, path, "each format once", "'" + s + "' again");
    t.formats.push_back(*format);
    record(path, at);
  }
}

}  // namespace saw::detail
