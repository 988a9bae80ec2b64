// The real-time loop's pacing (architecture.md, threads): the pacer (drivers/util/pacer.hpp)
// and what the loop thread does before its first deadline. The thread's setup (SCHED_FIFO, mlockall, CPU
// pin; best effort) is drivers/util/realtime_thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "daemon/controller.hpp"
#include "drivers/util/clock.hpp"
#include "drivers/util/pacer.hpp"
#include "drivers/util/realtime_thread.hpp"

namespace jointd::daemon {

using util::make_thread_realtime;
using util::monotonic_now_ns;
using util::RealtimeOptions;
using util::RealtimeSetup;

// The loop's pacing: absolute deadlines, deadlines a late wake-up missed skipped (util::Pacer,
// WhenBehind::kSkip).
using util::Pacer;

// Bytes of stack the loop thread touches before its first deadline (prepare_loop_thread).
inline constexpr std::size_t kStackPrefaultBytes = 256 * 1024;

// Everything the loop thread does before its first deadline, so that its first second is as
// punctual as its hundredth: the real-time setup (mlockall(MCL_CURRENT | MCL_FUTURE) faults in
// and locks every page mapped so far: tens of ms in a process with Fast DDS's threads), then
// kStackPrefaultBytes of stack and the pacer's own data touched, the clock and sleep calls made
// once, and only then the pacer's schedule started (restart()). Returns what setup got.
RealtimeSetup prepare_loop_thread(const RealtimeOptions& options, Pacer& pacer);

// The journal's sentence about the loop thread: "real-time thread: SCHED_FIFO 80, memory
// locked", "real-time thread: normal scheduling (--rt-priority 0: SCHED_OTHER, no real-time
// priority), memory locked", and what it runs without and why.
std::string describe(const RealtimeOptions& asked, const RealtimeSetup& got);

}  // namespace jointd::daemon
