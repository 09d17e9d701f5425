#pragma once
// The paper's published figures (studies/reference/paper_tables.yaml), read
// once, for the "paper" columns printed beside ours (raisc tune's gains
// table, raisc passive-study, the paper-tables stage).
#include <optional>
#include <string>

namespace raisc {

/// The file shipped in the source tree (compiled-in path), or $RAISC_PAPER_TABLES.
std::string paper_tables_path();

/// The value at a path of keys, e.g. {"table4", "passive", "B"}, as the
/// file writes it; "" when the paper gives none.
std::string paper_text(std::initializer_list<std::string> keys);

/// The same as a number; nullopt when the paper gives none.
std::optional<double> paper_value(std::initializer_list<std::string> keys);

}  // namespace raisc
