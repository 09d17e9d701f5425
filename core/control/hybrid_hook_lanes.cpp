// The hybrid skyhook-groundhook law in every number type of the loop (a lane-flag unit).
#include "core/control/hybrid_hook.hpp"

RAISC_INSTANTIATE_LAW(raisc::HybridHookLaw);
