#include "core/io/run_environment.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string_view>
#include <vector>

#include "core/io/content_hash.hpp"
#include <elf.h>
#ifdef __GLIBC__
#include <gnu/libc-version.h>
#endif
#include <link.h>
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

namespace {

/// The GNU build ID of the file this code was linked into (the linker's
/// SHA-1 of it, note NT_GNU_BUILD_ID in a PT_NOTE segment), as hex; empty
/// when it was linked without one. The raisc executable's own, or the
/// Python package's module when it runs there (not the interpreter's).
std::string gnu_build_id() {
  struct Search {
    ElfW(Addr) code;
    std::string id;
  } search{reinterpret_cast<ElfW(Addr)>(&gnu_build_id), {}};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* arg) -> int {
        auto& s = *static_cast<Search*>(arg);
        bool mine = false;  // does one of this object's loaded segments hold this function?
        for (int i = 0; i < info->dlpi_phnum && !mine; ++i) {
          const ElfW(Phdr)& ph = info->dlpi_phdr[i];
          const ElfW(Addr) lo = info->dlpi_addr + ph.p_vaddr;
          mine = ph.p_type == PT_LOAD && s.code >= lo && s.code < lo + ph.p_memsz;
        }
        if (!mine) return 0;
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const ElfW(Phdr)& ph = info->dlpi_phdr[i];
          if (ph.p_type != PT_NOTE) continue;
          const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
          const char* end = p + ph.p_memsz;
          while (p + sizeof(ElfW(Nhdr)) <= end) {
            ElfW(Nhdr) nh;
            std::memcpy(&nh, p, sizeof nh);
            const char* name = p + sizeof nh;
            const char* desc = name + ((nh.n_namesz + 3u) & ~3u);
            const char* next = desc + ((nh.n_descsz + 3u) & ~3u);
            if (next > end) break;
            if (nh.n_type == NT_GNU_BUILD_ID && nh.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
              static const char* kHex = "0123456789abcdef";
              for (std::size_t k = 0; k < nh.n_descsz; ++k) {
                const auto b = static_cast<unsigned char>(desc[k]);
                s.id += kHex[b >> 4];
                s.id += kHex[b & 15];
              }
              return 1;
            }
            p = next;
          }
        }
        return 1;  // this object has no build ID
      },
      &search);
  return search.id;
}

}  // namespace

const std::string& binary_identity() {
  static const std::string id = [] {
    if (std::string b = gnu_build_id(); !b.empty()) return b;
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

const std::string& math_library_identity() {
  static const std::string id = [] {
    // Arguments from a fixed linear congruential sequence, read through a
    // volatile so that no call is evaluated at compile time.
    volatile std::uint64_t seed = 0x9e3779b97f4a7c15ULL;
    std::uint64_t x = seed;
    auto next = [&x] {  // in [0, 1)
      x = x * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(x >> 11) * 0x1.0p-53;
    };
    Fnv1a h;
    auto add = [&h](double r) { h.update(std::string_view(reinterpret_cast<const char*>(&r), sizeof r)); };
    for (int i = 0; i < 4096; ++i) {
      const double a = 20.0 * next() - 10.0, b = 3.0 * next() + 1e-3, c = 100.0 * next();
      add(std::exp(a));
      add(std::log(b * c));
      add(std::pow(b, 0.3 * a));
      add(std::sin(1000.0 * c));
      add(std::cos(1000.0 * c));
      add(std::tan(a));
      add(std::atan2(a, b));
      add(std::log10(b * c));
    }
#ifdef __GLIBC__
    const std::string lib = std::string("glibc-") + gnu_get_libc_version();
#else
    const std::string lib = "libm";
#endif
    return lib + "/" + h.hex();  // no spaces: a journal header field
  }();
  return id;
}

std::string host_name() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return host;
}

}  // namespace raisc
