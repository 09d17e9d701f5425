#include "core/control/gain_set.hpp"

namespace raisc {

const GainSet* ControllerDatabase::find(const std::string& name) const {
  for (const auto& s : sets)
    if (s.name == name) return &s;
  return nullptr;
}

std::string ControllerDatabase::set_names() const {
  std::string out;
  for (const auto& s : sets) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

}  // namespace raisc
