// The row makers of the scene-key table (app/scene/scene_keys.cpp) and the walks over a map's rows that
// the reader and the resolved-scene writer share. Part of the scene reader; not a public interface.
// Each maker is typed on the struct holding the member, so a row can only set a member of that struct.
#pragma once

#include <climits>
#include <string>
#include <utility>
#include <vector>

#include "app/scene/enum_names.h"
#include "app/scene/json_text.h"
#include "app/scene/scene_keys.h"
#include "app/scene/scene_reader_internal.h"

namespace saw::detail {

template <class O>
O& ownerAs(void* p) {
  return *static_cast<O*>(p);
}
template <class O>
const O& ownerAs(const void* p) {
  return *static_cast<const O*>(p);
}

// A word standing for one value of a quantity ("rigid" -> 0). Written back as the word for that value,
// or, when the value is negative, for every negative value (the members document "< 0 means ...").
struct Sentinel {
  std::string word;
  Real value = 0;
  bool matches(Real v) const { return value < 0 ? v < 0 : v == value; }
};

// The key of map named name, or nullptr.
const SceneKey* findKey(const SceneKey& map, const std::string& name);
// The names of a map's keys, in table order (the reader's "known: ..." and "a map with keys ...").
std::vector<std::string> keyNames(const SceneKey& map);
// Reads every key of `map` from m into owner, then checks that each key m holds was read by a row.
void readKeys(const SceneKey& map, MapReader& m, void* owner, SceneBuilder& b);
// Writes every key of `map` held by owner as one JSON object (see SceneKey::write for indent).
void writeKeys(const SceneKey& map, std::string& out, int indent, const void* owner, const Scene& s);

template <class O>
SceneKey keyRow(const char* name, const char* member, std::string type, const char* meaning) {
  SceneKey k;
  k.name = name;
  k.member = member;
  k.type = std::move(type);
  k.meaning = meaning;
  k.owner = typeid(O);
  return k;
}

// The descriptive columns of a quantity, for rows that read one in their own way.
inline SceneKey describedAs(SceneKey k, Quantity q, const Range& r, std::vector<std::string> words = {}) {
  k.type = quantityNoun(q);
  k.unit = siUnitSymbol(q);
  k.range = r.text();
  k.words = std::move(words);
  return k;
}

template <class O>
SceneKey quantityKey(const char* name, Real O::*field, const char* member, Quantity q, Range r,
                     const char* meaning, Sentinel s = {}) {
  SceneKey k = describedAs(keyRow<O>(name, member, "", meaning), q, r,
                           s.word.empty() ? std::vector<std::string>{} : std::vector<std::string>{s.word});
  k.read = [field, q, r, s](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    m.quantityOr(self.name, q, ownerAs<O>(o).*field, r, s.word, s.value);
  };
  k.write = [field, s](const SceneKey&, std::string& out, int, const void* o, const Scene&) {
    const Real v = ownerAs<O>(o).*field;
    out += !s.word.empty() && s.matches(v) ? json::quoted(s.word) : json::number(v);
  };
  return k;
}

// An integer member of any width, read through long long in [lo, hi].
template <class O, class T>
SceneKey integerKey(const char* name, T O::*field, const char* member, long long lo, long long hi,
                    const char* meaning) {
  SceneKey k = keyRow<O>(name, member, "integer", meaning);
  k.range = hi == LLONG_MAX ? ">= " + std::to_string(lo)
                            : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  k.read = [field, lo, hi](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    long long v = static_cast<long long>(ownerAs<O>(o).*field);
    if (m.integer(self.name, v, lo, hi)) ownerAs<O>(o).*field = static_cast<T>(v);
  };
  k.write = [field](const SceneKey&, std::string& out, int, const void* o, const Scene&) {
    out += std::to_string(ownerAs<O>(o).*field);
  };
  return k;
}

template <class O>
SceneKey booleanKey(const char* name, bool O::*field, const char* member, const char* meaning) {
  SceneKey k = keyRow<O>(name, member, "true or false", meaning);
  k.read = [field](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    m.boolean(self.name, ownerAs<O>(o).*field);
  };
  k.write = [field](const SceneKey&, std::string& out, int, const void* o, const Scene&) {
    out += json::boolean(ownerAs<O>(o).*field);
  };
  return k;
}

template <class O>
SceneKey textKey(const char* name, std::string O::*field, const char* member, const char* meaning) {
  SceneKey k = keyRow<O>(name, member, "text", meaning);
  k.read = [field](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    m.text(self.name, ownerAs<O>(o).*field);
  };
  k.write = [field](const SceneKey&, std::string& out, int, const void* o, const Scene&) {
    out += json::quoted(ownerAs<O>(o).*field);
  };
  return k;
}

template <class O>
SceneKey colourKey(const char* name, Rgb O::*field, const char* member, const char* meaning) {
  SceneKey k = keyRow<O>(name, member, "colour", meaning);
  k.range = "'#rrggbb' or [r, g, b], each in [0, 1]";
  k.read = [field](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    m.colour(self.name, ownerAs<O>(o).*field);
  };
  k.write = [field](const SceneKey&, std::string& out, int, const void* o, const Scene&) {
    out += json::colour(ownerAs<O>(o).*field);
  };
  return k;
}

// One of a fixed set of words, each standing for one value of the member.
template <class O, class T>
SceneKey wordKey(const char* name, T O::*field, const char* member, std::vector<std::pair<std::string, T>> table,
                 const char* meaning) {
  SceneKey k = keyRow<O>(name, member, "one of", meaning);
  for (const auto& w : table) k.words.push_back(w.first);
  k.read = [field, table](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    m.choice(self.name, ownerAs<O>(o).*field, table);
  };
  k.write = [field, table](const SceneKey&, std::string& out, int, const void* o, const Scene&) {
    std::string word = "?";
    for (const auto& w : table)
      if (w.second == ownerAs<O>(o).*field) word = w.first;
    out += json::quoted(word);
  };
  return k;
}

// One of the words of enum E's names table (app/scene/enum_names.h).
template <class O, class E>
SceneKey enumKey(const char* name, E O::*field, const char* member, const char* meaning) {
  return wordKey<O, E>(name, field, member, wordTable<E>(), meaning);
}

// A nested map whose keys set members of C, reached from the owner O by childOf.
template <class O, class C, class F>
SceneKey mapKey(const char* name, F childOf, const char* meaning, std::vector<SceneKey> keys) {
  SceneKey k = keyRow<O>(name, "", "map", meaning);
  k.keys = std::move(keys);
  k.childOwner = typeid(C);
  k.child = [childOf](void* o) -> void* { return &childOf(ownerAs<O>(o)); };
  k.read = [](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    if (!m.has(self.name)) return;
    MapReader sub = m.sub(self.name, keyNames(self));
    readKeys(self, sub, self.child(o), b);
  };
  k.write = [](const SceneKey& self, std::string& out, int indent, const void* o, const Scene& s) {
    writeKeys(self, out, indent, self.child(const_cast<void*>(o)), s);
  };
  return k;
}

// A key read and written by its own functions: read(MapReader&, O&, SceneBuilder&) overlays the key if
// present; write(std::string& out, int indent, const O&, const Scene&) appends its JSON value.
template <class O, class R, class W>
SceneKey customKey(const char* name, const char* member, std::string type, const char* meaning, R read, W write) {
  SceneKey k = keyRow<O>(name, member, std::move(type), meaning);
  k.read = [read](const SceneKey&, MapReader& m, void* o, SceneBuilder& b) { read(m, ownerAs<O>(o), b); };
  k.write = [write](const SceneKey&, std::string& out, int indent, const void* o, const Scene& s) {
    write(out, indent, ownerAs<O>(o), s);
  };
  return k;
}

}  // namespace saw::detail
