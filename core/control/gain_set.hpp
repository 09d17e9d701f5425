#pragma once
// The controller database's contents (paper Fig 2, Sect 3.4) as data: tuned
// gain sets of one controller design, one per road class (or any name).
// The file format and its reader/writer are core/scenario/controller_database.hpp;
// RAISC (core/control/raisc_controller.hpp) switches between the sets.
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"

namespace raisc {

struct GainSet {
  std::string name;
  std::vector<std::pair<std::string, double>> gains;  ///< key (relative to controller.), value
  std::vector<SourceMark> marks;                      ///< where each gain was read
  YAML::Node metrics;                                 ///< optional
  YAML::Node provenance;                              ///< optional
};

struct ControllerDatabase {
  std::string file;
  std::string controller;
  std::string description;
  YAML::Node provenance;
  std::vector<GainSet> sets;

  const GainSet* find(const std::string& name) const;
  std::string set_names() const;  ///< "A, B, C"
};

}  // namespace raisc
