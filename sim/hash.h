// FNV-1a 64 (Fowler, Noll, Vo; offset basis 14695981039346656037, prime 1099511628211): the one hash of
// the project. It fingerprints resolved scene texts (the scene hash stamped into run.json and PNGs, the
// sweep and trade-off cache keys) and the solver state (World::stateHash). Not cryptographic: a cheap,
// stable, platform-independent identity for texts and byte arrays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace saw {

class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
  static constexpr std::uint64_t kPrime = 1099511628211ull;

  // Mixes the bytes in order; add(a) then add(b) equals add(a + b).
  Fnv1a64& add(const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h_ = (h_ ^ b[k]) * kPrime;
    return *this;
  }
  Fnv1a64& add(std::string_view text) { return add(text.data(), text.size()); }

  std::uint64_t value() const { return h_; }

  // 16 lower-case hex digits.
  std::string hex() const {
    std::string out(16, '0');
    for (int k = 0; k < 16; ++k) out[15 - k] = "0123456789abcdef"[(h_ >> (4 * k)) & 0xf];
    return out;
  }

 private:
  std::uint64_t h_ = kOffsetBasis;
};

// FNV-1a 64 of bytes, and as 16 lower-case hex digits.
inline std::uint64_t fnv1a64(std::string_view bytes) { return Fnv1a64().add(bytes).value(); }
inline std::string fnv1a64Hex(std::string_view text) { return Fnv1a64().add(text).hex(); }

// A hash value as 16 lower-case hex digits (the form fnv1a64Hex and run.json use).
inline std::string hashHex(std::uint64_t h) {
  std::string out(16, '0');
  for (int k = 0; k < 16; ++k) out[15 - k] = "0123456789abcdef"[(h >> (4 * k)) & 0xf];
  return out;
}

}  // namespace saw
