// libFuzzer entry for one target (RAISC_FUZZ_TARGET, a number of
// raisc::fuzz::Target), built by scripts/fuzz.sh with clang
// -fsanitize=fuzzer,address,undefined. A ConfigError is a refused input;
// any other exception aborts, which libFuzzer records as a crash.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "tests/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / "raisc_libfuzzer";
    std::filesystem::create_directories(d);
    return d.string();
  }();
  raisc::fuzz::run_one(static_cast<raisc::fuzz::Target>(RAISC_FUZZ_TARGET),
                       std::string_view(reinterpret_cast<const char*>(data), size), dir);
  return 0;
}
