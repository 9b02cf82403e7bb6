// The archives that a state struct's one field list drives. Each struct of the state lists its fields once,
// in a member `template <class Archive> void visit(Archive& a)`, by kind:
//
//   a.value(x)        a fixed-size value (number, or a plain struct without padding)
//   a.flag(b)         a bool, as one byte
//   a.text(s)         a string
//   a.list(v)         a vector of fixed-size values, of any length
//   a.beadArray(v)    a per-bead vector: one entry per bead (the consistency check requires it)
//   a.optionalBeadArray(v)  a per-bead vector that may also be empty (Gear's history under Verlet)
//   a.rng(g)          a std::mt19937_64, as its standard text form
//   a.textMap(m)      a map of text to text
//
// ArchiveWriter writes the bytes (sim/byte_stream.h), ArchiveReader reads them back, ArchiveHasher feeds the
// same bytes to FNV-1a without building them (so the state hash is the hash of the serialized bytes), and
// BeadCountCheck checks that every per-bead vector has one entry per bead. A writer visits a const state
// through const_cast: it only reads.
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

#include "sim/byte_stream.h"
#include "sim/hash.h"

namespace saw {

class ArchiveWriter {
 public:
  template <class T>
  void value(const T& v) { w_.put(v); }
  void flag(bool b) { w_.put(static_cast<std::uint8_t>(b)); }
  void text(const std::string& s) { w_.putString(s); }
  template <class V>
  void list(const V& v) { w_.putVector(v); }
  template <class V>
  void beadArray(const V& v) { w_.putVector(v); }
  template <class V>
  void optionalBeadArray(const V& v) { w_.putVector(v); }
  void rng(const std::mt19937_64& g) {
    std::ostringstream s;
    s << g;
    w_.putString(s.str());
  }
  template <class Map>
  void textMap(const Map& m) {
    w_.put(static_cast<std::uint64_t>(m.size()));
    for (const auto& [key, text] : m) {
      w_.putString(key);
      w_.putString(text);
    }
  }
  std::string take() { return w_.take(); }

 private:
  ByteWriter w_;
};

class ArchiveReader {
 public:
  explicit ArchiveReader(std::string_view bytes) : r_(bytes) {}
  template <class T>
  void value(T& v) { v = r_.get<T>(); }
  void flag(bool& b) { b = r_.get<std::uint8_t>() != 0; }
  void text(std::string& s) { s = r_.getString(); }
  template <class V>
  void list(V& v) { r_.getVector(v); }
  template <class V>
  void beadArray(V& v) { r_.getVector(v); }
  template <class V>
  void optionalBeadArray(V& v) { r_.getVector(v); }
  void rng(std::mt19937_64& g) {
    std::istringstream s(r_.getString());
    s >> g;
    if (s.fail()) r_.fail("a random-number generator state that does not parse");
  }
  template <class Map>
  void textMap(Map& m) {
    const auto n = r_.get<std::uint64_t>();
    if (n > r_.remaining()) r_.fail("more entries than bytes");
    m.clear();
    for (std::uint64_t k = 0; k < n; ++k) {
      std::string key = r_.getString();
      m[key] = r_.getString();
    }
  }
  ByteReader& bytes() { return r_; }

 private:
  ByteReader r_;
};

// The FNV-1a 64 of exactly the bytes ArchiveWriter would write.
class ArchiveHasher {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    h_.add(&v, sizeof v);
  }
  void flag(bool b) { value(static_cast<std::uint8_t>(b)); }
  void text(std::string_view s) {
    value(static_cast<std::uint64_t>(s.size()));
    h_.add(s);
  }
  template <class V>
  void list(const V& v) {
    value(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) h_.add(v.data(), v.size() * sizeof(typename V::value_type));
  }
  template <class V>
  void beadArray(const V& v) { list(v); }
  template <class V>
  void optionalBeadArray(const V& v) { list(v); }
  void rng(const std::mt19937_64& g) {
    std::ostringstream s;
    s << g;
    text(s.str());
  }
  template <class Map>
  void textMap(const Map& m) {
    value(static_cast<std::uint64_t>(m.size()));
    for (const auto& [key, text] : m) {
      this->text(key);
      this->text(text);
    }
  }
  std::uint64_t hash() const { return h_.value(); }

 private:
  Fnv1a64 h_;
};

// Every per-bead vector has `beads` entries (an optional one may be empty): the solver indexes them by bead.
class BeadCountCheck {
 public:
  explicit BeadCountCheck(std::size_t beads) : n_(beads) {}
  template <class T>
  void value(const T&) {}
  void flag(bool) {}
  void text(const std::string&) {}
  template <class V>
  void list(const V&) {}
  template <class V>
  void beadArray(const V& v) { ok_ = ok_ && v.size() == n_; }
  template <class V>
  void optionalBeadArray(const V& v) { ok_ = ok_ && (v.empty() || v.size() == n_); }
  void rng(const std::mt19937_64&) {}
  template <class Map>
  void textMap(const Map&) {}
  bool ok() const { return ok_; }

 private:
  std::size_t n_;
  bool ok_ = true;
};

// The bytes of one struct, and the struct back from them (the progress records of the run's outputs,
// app/run/run_observer.h). fromArchiveBytes throws SimError on bytes that are not exactly one such struct.
template <class T>
std::string toArchiveBytes(const T& s) {
  ArchiveWriter w;
  const_cast<T&>(s).visit(w);
  return w.take();
}
template <class T>
T fromArchiveBytes(std::string_view bytes) {
  ArchiveReader r(bytes);
  T s;
  s.visit(r);
  if (!r.bytes().atEnd()) r.bytes().fail("bytes after the end");
  return s;
}

// A const struct through a writing archive (which only reads it).
template <class Archive, class T>
void visitConst(Archive& a, const T& s) {
  const_cast<T&>(s).visit(a);
}

}  // namespace saw
