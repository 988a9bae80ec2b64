// The one clock reader of the tree: CLOCK_MONOTONIC in ns for the loop's deadlines, the buses'
// timeouts, the rig's wall-clock pacing and the tests' waits; another clock (CLOCK_REALTIME for
// wall-clock stamps) by the same call.
#pragma once

#include <time.h>

#include <cstdint>

namespace jointd::util {

inline std::int64_t clock_ns(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec;
}

inline std::int64_t monotonic_now_ns() { return clock_ns(CLOCK_MONOTONIC); }

// What turns a CLOCK_MONOTONIC stamp into wall-clock time, now. Asked at each use, not once:
// the wall clock is stepped (an arm's controller that boots before NTP has synchronised it),
// the monotonic one never is.
inline std::int64_t realtime_minus_monotonic_ns() {
  return clock_ns(CLOCK_REALTIME) - clock_ns(CLOCK_MONOTONIC);
}

}  // namespace jointd::util
