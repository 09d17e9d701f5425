#pragma once
// Reads the paper's published figures (studies/reference/paper_tables.yaml)
// for the "paper_" columns printed beside ours.
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace raisc::cli {

/// The file shipped in the source tree (compiled-in path), or $RAISC_PAPER_TABLES.
std::string paper_tables_path();

/// Value at a path of keys, e.g. {"table4", "passive", "B"}; nullopt when
/// the paper gives none.
std::optional<double> paper_value(std::initializer_list<std::string> keys);

}  // namespace raisc::cli
