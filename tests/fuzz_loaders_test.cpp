// A short seeded fuzz run of every loader of user input (tests/fuzz): the
// shipped files mutated RAISC_FUZZ_CASES times each (default 300); every
// input must be accepted or refused with a ConfigError, never anything else.
// Under scripts/sanitize.sh the same run is checked by AddressSanitizer and
// UBSan; scripts/fuzz.sh runs libFuzzer on the same targets for longer.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/fuzz/fuzz_targets.hpp"
#include "tests/support/cli_run.hpp"

using namespace raisc::fuzz;

TEST_CASE("every loader accepts or refuses mutated inputs, nothing else", "[fuzz]") {
  const char* env = std::getenv("RAISC_FUZZ_CASES");
  const long per_target = env ? std::atol(env) : 300;
  const std::string dir = raisc::test::scratch("fuzz").string();
  long total = 0, accepted = 0;
  for (const auto& t : targets()) {
    std::vector<std::string> seeds;
    for (const auto& f : t.seeds) seeds.push_back(raisc::test::slurp(std::string(RAISC_SOURCE_DIR) + "/" + f));
    REQUIRE(!seeds.front().empty());
    for (const auto& s : seeds) CHECK(run_one(t.target, s, dir));  // the shipped files themselves load
    for (long k = 0; k < per_target; ++k) {
      const auto& a = seeds[static_cast<std::size_t>(k) % seeds.size()];
      const auto& b = seeds[static_cast<std::size_t>(k + 1) % seeds.size()];
      const std::string input = mutate(a, b, 0x5eedULL * 1000003ULL + static_cast<unsigned long long>(k) * 7919ULL +
                                                 static_cast<unsigned long long>(t.target));
      INFO(t.name << " case " << k);
      bool ok = false;
      CHECK_NOTHROW(ok = run_one(t.target, input, dir));
      accepted += ok;
      ++total;
    }
  }
  WARN("fuzz: " << total << " mutated inputs, " << accepted << " accepted, " << (total - accepted)
                << " refused with a ConfigError, 0 findings");
}
