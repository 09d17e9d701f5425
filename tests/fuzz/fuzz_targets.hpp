#pragma once
// The fuzz targets: every loader of user input (docs/hardening.md), fed
// arbitrary bytes. A loader may accept the input or refuse it with a
// ConfigError; anything else (another exception, a crash, a sanitizer
// report, a hang) is a finding. Used by the libFuzzer executables
// (scripts/fuzz.sh, clang) and by the seeded mutation driver in the tests.
#include <string>
#include <string_view>
#include <vector>

namespace raisc::fuzz {

enum class Target { config, study, controller_database, classifier_model, numeric_csv, bench_csv, bench_design };

struct TargetInfo {
  Target target;
  std::string name;                ///< e.g. "study"
  std::vector<std::string> seeds;  ///< shipped files (relative to the source tree) that start the corpus
};

const std::vector<TargetInfo>& targets();

/// Writes `data` to a file in `scratch_dir`, loads it with the target's
/// loader and exercises what was loaded (expands a study's cases, applies a
/// database's gain sets, classifies a few frames with a model). Returns true
/// when the input was accepted, false when it was refused with ConfigError;
/// any other exception propagates.
bool run_one(Target t, std::string_view data, const std::string& scratch_dir);

/// A deterministic mutation of `input` (byte flips, insertions of YAML and
/// CSV tokens, deletions, duplicated and swapped lines, truncation, splices
/// with `other`), from `seed`.
std::string mutate(const std::string& input, const std::string& other, unsigned long long seed);

}  // namespace raisc::fuzz
