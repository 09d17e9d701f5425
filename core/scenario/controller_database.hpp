#pragma once
// The controller database (paper Fig 2, Sect 3.4): tuned gain sets of one
// controller design, one set per road class (or any name), as a YAML file:
//
//   raisc: controller_database      # format marker (required)
//   controller: hosm                # controller.type the gains belong to
//   description: free text          # optional
//   provenance: {...}               # optional, free-form (written by raisc tune)
//   sets:
//     A:
//       gains: {kappa1: 332, kappa2: 365, beta1: 14, beta2: 1.7}
//       metrics: {...}              # optional, free-form
//       provenance: {...}           # optional, free-form
//
// Reading is strict: unknown keys are errors with file:line:column; gain
// keys and ranges are checked when a set is applied to a configuration.
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"
#include "core/control/gain_set.hpp"
#include "core/scenario/yaml_config.hpp"

namespace raisc {

ControllerDatabase read_controller_database(const std::string& file);
/// Written atomically.
void write_controller_database(const std::string& file, const ControllerDatabase& db);
/// The file's text (for a command that commits several files together).
std::string controller_database_text(const ControllerDatabase& db);

/// Which set a run uses: `requested` when given; otherwise the set named
/// after the run's ISO road class, or the only set. Throws ConfigError
/// listing the sets when none fits.
const GainSet& choose_gain_set(const ControllerDatabase& db, const std::string& requested,
                               const RoadConfig& road);

/// Sets controller.type and every gain of the set (with their file marks).
/// Throws ConfigError when cfg already names another controller type
/// explicitly (`explicit_type`).
void apply_gain_set(const ControllerDatabase& db, const GainSet& set, ScenarioConfig& cfg, ConfigSources& src);

}  // namespace raisc
