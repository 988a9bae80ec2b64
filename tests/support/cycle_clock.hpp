// Fixed-rate cycles for tests that drive a master against another process: the daemon's pacer
// (drivers/util/pacer.hpp), skipping deadlines a late wake-up missed instead of running them
// back to back (a burst of SYNCs no drive can answer in time is not a cycle).
#pragma once

#include <cstdint>

#include "drivers/util/clock.hpp"
#include "drivers/util/pacer.hpp"

namespace jointd::test {

inline std::int64_t mono_ns() { return util::monotonic_now_ns(); }

class CycleClock {
 public:
  explicit CycleClock(std::int64_t period_ns) : pacer_(period_ns) {}
  // Waits for the next deadline; returns the time it woke.
  std::int64_t wait() { return pacer_.wait().start_ns; }

 private:
  util::Pacer pacer_;
};

}  // namespace jointd::test
