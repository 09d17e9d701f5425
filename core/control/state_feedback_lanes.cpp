// The linear state-feedback law (skyhook, LQR) in every number type of the loop (a lane-flag unit).
#include "core/control/state_feedback.hpp"

RAISC_INSTANTIATE_LAW(raisc::StateFeedbackLaw);
