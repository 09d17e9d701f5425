#pragma once
// FNV-1a 64-bit hashes, written as 16 hex digits: the study cache keys,
// the journal's per-row checksums and the binary's identity.
#include <cstdint>
#include <string>
#include <string_view>

namespace raisc {

/// Incremental FNV-1a 64.
class Fnv1a {
 public:
  void update(std::string_view bytes) {
    for (unsigned char c : bytes) {
      h_ ^= c;
      h_ *= 0x100000001b3ULL;
    }
  }
  std::uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

/// FNV-1a 64 of `text` as 16 hex digits.
std::string content_hash(std::string_view text);

}  // namespace raisc
