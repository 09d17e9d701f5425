#pragma once
// A request to stop the work in progress, from a front end that cannot
// simply end the process (the Python package's Ctrl-C, python/src). Once
// it is set, the task pool hands out no more tasks and the batch throws
// Interrupted after the tasks running have ended; a closed-loop run in
// progress ends early (its result is never reported: the batch throws).
// One flag for the process: a front end sets it, waits for its call to
// return, then clears it.
#include <stdexcept>

namespace raisc {

void request_interrupt();
void clear_interrupt();
bool interrupt_requested();

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Throws Interrupted when a stop was requested.
inline void throw_if_interrupted() {
  if (interrupt_requested()) throw Interrupted();
}

}  // namespace raisc
