// The fixed-rate tick loop: tick, let the backend advance its (fake or simulated) clock, repeat.
#include <stdexcept>

#include "runtime/bt/bt.h"

namespace btgc::bt {

RunResult run(const Tree& tree, Backend& backend, const RunOptions& options,
              TickObserver* observer) {
  if (!(options.tick_period > 0)) {
    throw std::invalid_argument("RunOptions::tick_period must be positive");
  }
  RunContext context(tree, backend);
  RunResult result;
  // Half a period of slack so that accumulated floating-point time does not drop the last tick.
  const double deadline = backend.time() + options.max_time + 0.5 * options.tick_period;
  bool settled = false;  // the last FAILURE already waited for the world to settle
  while (true) {
    result.time = backend.time();
    result.status = context.tickOnce();
    ++result.ticks;
    const bool running = result.status == NodeStatus::Running;
    result.fault = backend.fault();
    if (!result.fault.empty()) {
      if (running) context.haltTree();
      result.status = NodeStatus::Failure;
    } else if (running && backend.time() + options.tick_period > deadline) {
      result.timed_out = true;
      context.haltTree();  // stops running policies; the halts join this tick's changes
    }
    if (observer) {
      observer->onTick(
          context, TickRecord{result.ticks, result.time, result.status, &context.lastChanges()});
    }
    if (!result.fault.empty()) break;
    if (result.status == NodeStatus::Failure && !settled && options.settle_time > 0 &&
        backend.time() + options.settle_time < deadline) {
      settled = true;  // once: a failure that persists after the world came to rest is final
      backend.advance(options.settle_time);
      continue;
    }
    if (result.status != NodeStatus::Failure) settled = false;
    if (!running || result.timed_out) break;
    backend.advance(options.tick_period);
  }
  return result;
}

}  // namespace btgc::bt
