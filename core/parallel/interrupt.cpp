#include "core/parallel/interrupt.hpp"

#include <atomic>

namespace raisc {
namespace {
std::atomic<bool> requested{false};
}  // namespace

void request_interrupt() { requested.store(true); }
void clear_interrupt() { requested.store(false); }
bool interrupt_requested() { return requested.load(std::memory_order_relaxed); }

}  // namespace raisc
