// The fixed-command law (passive, constant) in every number type of the loop (a lane-flag unit).
#include "core/control/fixed_command.hpp"

RAISC_INSTANTIATE_LAW(raisc::FixedCommandLaw);
