#include "core/io/run_environment.hpp"

#include <ctime>
#include <fstream>
#include <string_view>
#include <vector>

#include "core/io/content_hash.hpp"
#include <unistd.h>

namespace raisc {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

const std::string& binary_identity() {
  static const std::string id = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::string("unknown");
    Fnv1a h;
    std::vector<char> buf(1 << 16);
    while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0)
      h.update(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())));
    return h.hex();
  }();
  return id;
}

std::string host_name() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return host;
}

}  // namespace raisc
