#pragma once
// 64-bit FNV-1a: a stable hash of explicit fields or bytes, the same on every
// build (world-state hashes in determinism tests, config-file hashes in records).

#include <bit>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

namespace sb {

/// Incremental FNV-1a. Feed explicit fields, never raw struct bytes (padding is unspecified).
class Fnv1a {
 public:
  /// Adds the 8 bytes of v, least significant first.
  void Add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) AddByte(static_cast<unsigned char>(v >> (8 * i)));
  }
  /// Adds a double's bit pattern.
  void Add(double d) { Add(std::bit_cast<std::uint64_t>(d)); }
  /// Adds bytes.
  void Add(std::string_view bytes) {
    for (const char c : bytes) AddByte(static_cast<unsigned char>(c));
  }
  /// The hash so far.
  std::uint64_t value() const { return h_; }

 private:
  void AddByte(unsigned char b) {
    h_ ^= b;
    h_ *= 0x100000001b3ull;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

/// A hash as the records write it: "0x" and lowercase hex digits, no padding.
inline std::string HashHex(std::uint64_t v) {
  std::ostringstream o;
  o << "0x" << std::hex << v;
  return o.str();
}

}  // namespace sb
