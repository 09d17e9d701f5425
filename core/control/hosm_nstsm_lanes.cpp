// HOSM-NSTSM's law in every number type of the loop (a lane-flag unit).
#include "core/control/hosm_nstsm.hpp"

RAISC_INSTANTIATE_LAW(raisc::HosmLaw);
