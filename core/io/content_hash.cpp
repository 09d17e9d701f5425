#include "core/io/content_hash.hpp"

#include <cstdio>

namespace raisc {

std::string Fnv1a::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

std::string content_hash(std::string_view text) {
  Fnv1a h;
  h.update(text);
  return h.hex();
}

}  // namespace raisc
