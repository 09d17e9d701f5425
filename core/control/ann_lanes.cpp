// The ANN baseline's law in every number type of the loop (a lane-flag unit).
#include "core/control/ann.hpp"

RAISC_INSTANTIATE_LAW(raisc::AnnLaw);
