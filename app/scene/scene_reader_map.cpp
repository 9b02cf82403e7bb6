// MapReader: reading one YAML map section with checked keys, typed conversion and provenance; and the
// walk that reads a map's keys with the rows of the key table.
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/scene/enum_names.h"
#include "app/scene/nearest_word.h"
#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_reader_internal.h"

namespace saw::detail {

namespace {

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

bool Range::contains(double v) const {
  if (hasLo && (loOpen ? !(v > lo) : !(v >= lo))) return false;
  if (hasHi && (hiOpen ? !(v < hi) : !(v <= hi))) return false;
  return true;
}

std::string Range::text() const {
  if (hasLo && hasHi)
    return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hiOpen ? ")" : "]");
  if (hasLo) return std::string(loOpen ? "> " : ">= ") + formatNumber(lo);
  if (hasHi) return std::string(hiOpen ? "< " : "<= ") + formatNumber(hi);
  return "";
}

std::string describeFound(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  return nearestWord(word, candidates);
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  std::string near = closest(word, candidates);
  if (!near.empty()) return "did you mean '" + near + "'?";
  return "known: " + joinKeys(candidates);
}

std::string showSi(double v, const std::string& unit) {
  return formatNumber(v) + (unit.empty() ? "" : " " + unit);
}

std::string showMm(double metres) { return formatNumber(metres * 1e3) + " mm"; }

MapReader::MapReader(SceneBuilder& b, const YAML::Node& node, std::string path,
                     std::vector<std::string> keys)
    : b_(b), node_(node), path_(std::move(path)) {
  const std::string where = path_.empty() ? "the scene" : "'" + path_ + "'";
  if (!node.IsMap())
    b_.fail(b_.locOf(node, node), path_,
            keys.empty() ? "a map" : "a map with keys " + joinKeys(keys), describeFound(node));
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: the iterator yields a temporary pair
    const std::string keyPath = [&] {
      std::string k = key.IsScalar() ? key.Scalar() : "?";
      return path_.empty() ? k : path_ + "." + k;
    }();
    if (!key.IsScalar())
      b_.fail(b_.locOf(key, key), keyPath, "a plain key", describeFound(key));
    const std::string& name = key.Scalar();
    if (!keys.empty() && std::find(keys.begin(), keys.end(), name) == keys.end())
      b_.fail(b_.locOf(key, key), keyPath, "one of the keys of " + where, "'" + name + "'",
              suggestion(name, keys));
    for (const auto& e : entries_)
      if (e.first.Scalar() == name)
        b_.fail(b_.locOf(key, key), keyPath, "each key once in " + where, "'" + name + "' again",
                "the first is at line " + std::to_string(e.first.Mark().line + 1));
    entries_.emplace_back(key, it->second);
  }
}

bool MapReader::has(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first.Scalar() == key) return true;
  return false;
}

YAML::Node MapReader::value(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first.Scalar() == key) return e.second;
  return YAML::Node();
}

Loc MapReader::locOf(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first.Scalar() == key) return b_.locOf(e.second, e.first);
  return b_.locOf(node_, node_);
}

void MapReader::fail(const std::string& key, const std::string& expected,
                     const std::string& note) const {
  b_.fail(locOf(key), pathOf(key), expected, describeFound(value(key)), note);
}

void MapReader::record(const std::string& key) const {
  b_.record(pathOf(key), locOf(key));
  markRead(key);
}

void MapReader::markRead(const std::string& key) const { read_.push_back(key); }

std::vector<std::string> MapReader::unqueried() const {
  std::vector<std::string> left;
  for (const auto& e : entries_)
    if (std::find(read_.begin(), read_.end(), e.first.Scalar()) == read_.end()) left.push_back(e.first.Scalar());
  return left;
}

std::string MapReader::scalarOf(const std::string& key, const std::string& expected) const {
  YAML::Node v = value(key);
  if (!v.IsScalar()) fail(key, expected);
  return v.Scalar();
}

bool MapReader::quantity(const std::string& key, Quantity q, Real& out, Range r) {
  return quantityOr(key, q, out, r, {}, 0);
}

bool MapReader::quantityOr(const std::string& key, Quantity q, Real& out, Range r,
                           const std::string& word, Real wordValue) {
  if (!has(key)) return false;
  const std::string orWord = word.empty() ? "" : " or '" + word + "'";
  const std::string s = scalarOf(key, quantityDescription(q) + orWord);
  if (!word.empty() && s == word) {
    out = wordValue;
    record(key);
    return true;
  }
  Real v = 0;
  try {
    v = parseQuantity(s, q);
  } catch (const QuantityError& e) {
    b_.fail(locOf(key), pathOf(key), e.expected() + orWord, "'" + s + "'", e.detail());
  }
  if (!r.contains(v)) fail(key, quantityNoun(q) + " " + r.text() + orWord);
  out = v;
  record(key);
  return true;
}

bool MapReader::integer(const std::string& key, long long& out, long long lo, long long hi) {
  if (!has(key)) return false;
  const std::string expected = hi == LLONG_MAX ? "an integer >= " + std::to_string(lo)
                                               : "an integer in [" + std::to_string(lo) + ", " +
                                                     std::to_string(hi) + "]";
  const std::string s = scalarOf(key, expected);
  long long v = 0;
  const char* first = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) fail(key, expected);
  out = v;
  record(key);
  return true;
}

bool MapReader::integer(const std::string& key, int& out, int lo, int hi) {
  long long v = out;
  if (!integer(key, v, lo, hi)) return false;
  out = static_cast<int>(v);
  return true;
}

bool MapReader::boolean(const std::string& key, bool& out) {
  if (!has(key)) return false;
  const std::string s = scalarOf(key, "true or false");
  if (s == "true" || s == "True" || s == "TRUE") out = true;
  else if (s == "false" || s == "False" || s == "FALSE") out = false;
  else fail(key, "true or false");
  record(key);
  return true;
}

bool MapReader::text(const std::string& key, std::string& out) {
  if (!has(key)) return false;
  out = scalarOf(key, "a string");
  record(key);
  return true;
}

bool MapReader::colour(const std::string& key, Rgb& out) {
  if (!has(key)) return false;
  const std::string expected = "a colour ('#rrggbb' or [r, g, b], each in [0, 1])";
  YAML::Node v = value(key);
  Rgb c;
  if (v.IsScalar()) {
    const std::string& s = v.Scalar();
    int d[6];
    bool ok = s.size() == 7 && s[0] == '#';
    for (int i = 0; ok && i < 6; ++i) ok = (d[i] = hexDigit(s[static_cast<size_t>(i) + 1])) >= 0;
    if (!ok) fail(key, expected);
    c = {(d[0] * 16 + d[1]) / 255.0f, (d[2] * 16 + d[3]) / 255.0f, (d[4] * 16 + d[5]) / 255.0f};
  } else if (v.IsSequence() && v.size() == 3) {
    float* channel[3] = {&c.r, &c.g, &c.b};
    for (size_t i = 0; i < 3; ++i) {
      Real x = 0;
      try {
        x = v[i].IsScalar() ? parseQuantity(v[i].Scalar(), Quantity::Dimensionless) : -1;
      } catch (const QuantityError&) {
        x = -1;
      }
      if (!(x >= 0 && x <= 1))
        b_.fail(b_.locOf(v[i], v), pathOf(key) + "[" + std::to_string(i) + "]",
                "a colour channel in [0, 1]", describeFound(v[i]));
      *channel[i] = static_cast<float>(x);
    }
  } else if (v.IsNull()) {
    fail(key, expected, "an unquoted '#' starts a YAML comment: write \"#22b233\" in quotes");
  } else {
    fail(key, expected);
  }
  out = c;
  record(key);
  return true;
}

int MapReader::choiceIndex(const std::string& key, const std::vector<std::string>& names) {
  if (!has(key)) return -1;
  const std::string expected = "one of " + wordList(names);
  const std::string s = scalarOf(key, expected);
  for (size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) {
      record(key);
      return static_cast<int>(i);
    }
  const std::string near = closest(s, names);
  fail(key, expected, near.empty() ? "" : "did you mean '" + near + "'?");
}

MapReader MapReader::sub(const std::string& key, std::vector<std::string> keys) const {
  YAML::Node v = value(key);
  if (!v.IsMap()) fail(key, keys.empty() ? "a map" : "a map with keys " + joinKeys(keys));
  record(key);
  return MapReader(b_, v, pathOf(key), std::move(keys));
}

const SceneKey* findKey(const SceneKey& map, const std::string& name) {
  for (const SceneKey& k : map.keys)
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> keyNames(const SceneKey& map) {
  std::vector<std::string> names;
  for (const SceneKey& k : map.keys) names.push_back(k.name);
  return names;
}

void readKeys(const SceneKey& map, MapReader& m, void* owner, SceneBuilder& b) {
  for (const SceneKey& k : map.keys) k.read(k, m, owner, b);
  // The map accepts exactly its rows' names, so a key left unread is a row that forgot its key.
  if (const std::vector<std::string> left = m.unqueried(); !left.empty())
    throw std::logic_error("scene key table: no row read '" + m.pathOf(left.front()) + "'");
}

}  // namespace saw::detail
