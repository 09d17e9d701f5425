// I-HOSM's law in every number type of the loop (a lane-flag unit).
#include "core/control/ihosm.hpp"

RAISC_INSTANTIATE_LAW(raisc::IhosmLaw);
