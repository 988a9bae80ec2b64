// Fixed-rate cycles for tests that drive a master against another process: sleeps to absolute
// deadlines and, like the daemon's pacer, skips deadlines a late wake-up missed instead of
// running them back to back (a burst of SYNCs no drive can answer in time is not a cycle).
#pragma once

#include <chrono>
#include <cstdint>
#include <thread>

namespace jointd::test {

inline std::int64_t mono_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

class CycleClock {
 public:
  explicit CycleClock(std::int64_t period_ns)
      : period_ns_(period_ns), next_ns_(mono_ns() + period_ns) {}
  // Waits for the next deadline; returns the time it woke.
  std::int64_t wait() {
    std::this_thread::sleep_until(
        std::chrono::steady_clock::time_point(std::chrono::nanoseconds(next_ns_)));
    const std::int64_t now = mono_ns();
    next_ns_ += period_ns_ * (1 + (now - next_ns_) / period_ns_);
    return now;
  }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_;
};

}  // namespace jointd::test
