// Plain binary encoding for checkpoints: fixed-size values in host byte order, vectors and strings
// with a 64-bit length in front. The reader checks every length against what is left, so damaged
// bytes give an error, never a huge allocation or a read past the end.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sim/sim_error.h"

namespace saw {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class Vector>
  void putVector(const Vector& v) {
    put(static_cast<std::uint64_t>(v.size()));
    // An empty vector's data() may be null, which memcpy must never see.
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(typename Vector::value_type));
  }
  void putString(std::string_view s) {
    put(static_cast<std::uint64_t>(s.size()));
    out_.append(s);
  }
  const std::string& bytes() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : in_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  template <class Vector>
  void getVector(Vector& v) {
    using E = typename Vector::value_type;
    const auto n = get<std::uint64_t>();
    if (n > (in_.size() - at_) / sizeof(E)) fail("a list longer than the bytes left");
    v.resize(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(v.data(), in_.data() + at_, static_cast<std::size_t>(n) * sizeof(E));
    at_ += static_cast<std::size_t>(n) * sizeof(E);
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    if (n > in_.size() - at_) fail("a text longer than the bytes left");
    std::string s(in_.substr(at_, static_cast<std::size_t>(n)));
    at_ += static_cast<std::size_t>(n);
    return s;
  }
  bool atEnd() const { return at_ == in_.size(); }
  std::size_t remaining() const { return in_.size() - at_; }
  [[noreturn]] void fail(const char* what) const {
    throw SimError(std::string("damaged state: ") + what + " at byte " + std::to_string(at_));
  }

 private:
  void need(std::size_t n) const {
    if (n > in_.size() - at_) fail("ends early");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

}  // namespace saw
