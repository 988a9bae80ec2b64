// CLOCK_REALTIME in seconds since the epoch: what the tests compare wall-clock stamps with
// (rt/joint_states, MCAP log times, pcap frame times).
#pragma once

#include "drivers/util/clock.hpp"

namespace jointd::test {

inline double wall_clock_s() {
  return 1e-9 * static_cast<double>(util::clock_ns(CLOCK_REALTIME));
}

}  // namespace jointd::test
