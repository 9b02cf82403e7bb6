// The keys of output.fields that need more than a quantity: lengths in bead diameters ("1 d"), the
// time-average window [from, to] and the list of quantities.
#include <cstdlib>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "app/scene/enum_names.h"
#include "app/scene/interval_times.h"
#include "app/scene/scene_limits.h"
#include "app/scene/scene_reader_internal.h"

namespace saw::detail {

void SceneBuilder::applyDiameterMultiple(MapReader& m, const std::string& key, Real& out) {
  if (!m.has(key)) return;
  m.markRead(key);
  const std::string expected = "a multiple of the mean bead diameter > 0, e.g. '1 d' or 0.5";
  const YAML::Node v = m.value(key);
  if (!v.IsScalar()) m.fail(key, expected);
  std::string text = v.Scalar();
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (!text.empty() && text.back() == 'd') {
    text.pop_back();
    while (!text.empty() && text.back() == ' ') text.pop_back();
  }
  char* end = nullptr;
  const double value = text.empty() ? 0 : std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value > 0) || !(value < 1e6))
    fail(m.locOf(key), m.pathOf(key), expected, "'" + v.Scalar() + "'");
  out = value;
  record(m.pathOf(key), m.locOf(key));
}

std::pair<Real, Real> SceneBuilder::readTimeWindow(MapReader& m, const std::string& key, bool toMayBeEnd) {
  m.markRead(key);
  const std::string path = m.pathOf(key);
  const std::string expected =
      std::string("[from, to]: two times with from < to") + (toMayBeEnd ? ", to a time or 'end'" : "");
  const YAML::Node list = m.value(key);
  if (!list.IsSequence() || list.size() != 2) fail(m.locOf(key), path, expected, describeFound(list));
  Real t[2] = {0, -1};
  for (std::size_t i = 0; i < 2; ++i) {
    const Loc at = locOf(list[i], list);
    const std::string item = path + "[" + std::to_string(i) + "]";
    if (!list[i].IsScalar()) fail(at, item, expected, describeFound(list[i]));
    if (toMayBeEnd && i == 1 && list[i].Scalar() == "end") continue;
    try {
      t[i] = parseQuantity(list[i].Scalar(), Quantity::Time);
    } catch (const QuantityError& e) {
      fail(at, item, e.expected() + (toMayBeEnd && i == 1 ? " or 'end'" : ""), "'" + list[i].Scalar() + "'", e.detail());
    }
    if (!(t[i] >= 0)) fail(at, item, "a time >= 0", "'" + list[i].Scalar() + "'");
  }
  if (t[1] >= 0 && !(t[0] < t[1]))
    fail(m.locOf(key), path, expected, "[" + list[0].Scalar() + ", " + list[1].Scalar() + "]");
  record(path, m.locOf(key));
  return {t[0], t[1]};
}

void SceneBuilder::applyFieldAverage(MapReader& m, FieldOutput& f) {
  if (!m.has("average")) return;
  std::tie(f.averageFrom, f.averageTo) = readTimeWindow(m, "average", true);
}

void SceneBuilder::applyFieldQuantities(MapReader& m, FieldOutput& f) {
  if (!m.has("quantities")) return;
  m.markRead("quantities");
  const YAML::Node list = m.value("quantities");
  const std::vector<std::string> names = wordsOf<FieldQuantity>();
  const std::string each = wordList(names);
  if (!list.IsSequence() || list.size() == 0)
    m.fail("quantities", "a list of one or more quantities, each " + each);
  forget("output.fields.quantities");
  record("output.fields.quantities", m.locOf("quantities"));
  f.quantities.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "output.fields.quantities[" + std::to_string(i) + "]";
    const Loc at = locOf(list[i], list);
    if (!list[i].IsScalar()) fail(at, path, each, describeFound(list[i]));
    const std::string& s = list[i].Scalar();
    const std::optional<FieldQuantity> q = parse<FieldQuantity>(s);
    if (!q) fail(at, path, each, "'" + s + "'", suggestion(s, names));
    for (FieldQuantity g : f.quantities)
      if (g == *q) fail(at, path, "each quantity once", "'" + s + "' again");
    f.quantities.push_back(*q);
    record(path, at);
  }
}

}  // namespace saw::detail
