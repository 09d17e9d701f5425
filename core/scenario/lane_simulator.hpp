#pragma once
// The lane simulator (issue 18): up to simd::kGroupLanes closed-loop runs
// advanced in lockstep (one vector, or a simd::Pair of two or three whose
// operations alternate so that their latencies overlap), one scenario per
// lane (particles x road realisations x plant scatter): the plant, the road
// lookup, the metrics and the laws of HOSM-NSTSM, I-HOSM, skyhook, LQR and
// the ANN in vector lanes; on a realistic suite, when every lane's estimator
// is a Kalman filter of one recursion (its phases, delays and prediction
// too), the filters run in lanes, and so do the sensors and their noise
// draws when every lane's channels are the same (SensorLanes, delay lines
// and holds too); otherwise each lane's sensor bank and estimator run
// scalar. RAISC runs HOSM-NSTSM's law in lanes, each lane's constants
// those of the set its own classifier (scalar, lane by lane) chose from the
// accelerations of that lane's measurement (true, noisy, or the sensors'
// readings, as RaiscController::command reads them). A lane's step observer
// (SimulationSetup::on_step: the classifier's signal capture) is called
// lane by lane with the values simulate() gives it. A lane that diverges
// keeps its result and is masked (its state zeroed, its sums no longer read,
// its observer no longer called); the loop ends when every lane is done.
//
// Each lane's SimResult equals simulate() of its setup bit for bit: the same
// operations in the same order (loop_parts.hpp, the templates of
// quarter_car.hpp and hosm_law.hpp, core/simd/lanes.hpp), so results do not
// depend on which lane or group a scenario lands in.
#include <vector>

#include "core/scenario/simulator.hpp"

namespace raisc {

/// Whether a setup can share a lane group with `first` (same simulation
/// parameters, both with or both without the actuator; step observers are
/// called lane by lane, so they do not matter).
bool lane_compatible(const SimulationSetup& first, const SimulationSetup& other);

/// Runs every setup (any number; compatible ones in groups of up to
/// kGroupLanes, one vector for kLanes or fewer, a pair for 2 kLanes or
/// fewer, a triple above; a setup with no
/// compatible company alone with simulate(), which tabulates no road) and
/// returns their results in order.
/// Throws ConfigError for an invalid setup, as simulate() does.
std::vector<SimResult> simulate_lanes(const std::vector<SimulationSetup>& setups);

/// The widest lane group of this build (simd::kGroupLanes: 3 kLanes with
/// AVX2's 4 lanes, else 2 kLanes; CMake's RAISC_GROUP_VECTORS): the batch evaluator's group size.
int lane_count();

}  // namespace raisc
