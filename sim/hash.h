// FNV-1a, 64 bit (Fowler, Noll, Vo; the published offset basis and prime), the one hash of the project:
// state hashes, scene hashes, checkpoint checksums. Not cryptographic: it detects accidents (a changed
// setting, a damaged file), not tampering.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace saw {

class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
  static constexpr std::uint64_t kPrime = 1099511628211ull;

  Fnv1a64& add(const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h_ = (h_ ^ b[k]) * kPrime;
    return *this;
  }
  Fnv1a64& add(std::string_view s) { return add(s.data(), s.size()); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = kOffsetBasis;
};

inline std::uint64_t fnv1a64(std::string_view s) { return Fnv1a64().add(s).value(); }

// 16 lower-case hex digits.
inline std::string hashHex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

inline std::string fnv1a64Hex(std::string_view s) { return hashHex(fnv1a64(s)); }

}  // namespace saw
