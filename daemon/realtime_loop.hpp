// The real-time loop's pacing (architecture.md, threads): a pacer that sleeps to absolute
// CLOCK_MONOTONIC deadlines and measures wake-up latency, compute time and overruns, and what
// the loop thread does before its first deadline. The thread's setup (SCHED_FIFO, mlockall, CPU
// pin; best effort) is drivers/util/realtime_thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "daemon/controller.hpp"
#include "drivers/util/realtime_thread.hpp"

namespace jointd::daemon {

using util::make_thread_realtime;
using util::monotonic_now_ns;
using util::RealtimeOptions;
using util::RealtimeSetup;

// Absolute-deadline pacing: wait() sleeps until the next deadline and reports the cycle's
// timing; done() marks the end of the cycle's work (for the compute time). A cycle that starts
// after its deadline is an overrun; far behind (10 periods) the schedule restarts from now
// instead of bursting to catch up.
class Pacer {
 public:
  explicit Pacer(std::int64_t period_ns);
  // The schedule starts over: the next deadline one period from now (the first one is set by
  // the constructor; prepare_loop_thread restarts it once the thread is ready).
  void restart();
  CycleTiming wait();
  void done();
  std::int64_t period_ns() const { return period_ns_; }
  // The deadline the next wait() sleeps to (CLOCK_MONOTONIC ns).
  std::int64_t next_deadline_ns() const { return next_ns_; }
  // Wake-up latency distribution: 1 µs bins up to 1 ms, then 100 µs bins up to 10 ms, the last
  // bin open. Quantile q in [0, 1] in µs (the bin's upper edge), 0 before any cycle.
  double latency_quantile_us(double q) const;
  std::uint64_t cycles() const { return cycles_; }

 private:
  friend RealtimeSetup prepare_loop_thread(const RealtimeOptions& options, Pacer& pacer);
  static constexpr int kFineBins = 1000, kCoarseBins = 90;
  std::array<std::uint64_t, kFineBins + kCoarseBins + 1> histogram_{};
  std::uint64_t cycles_ = 0;
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  std::int64_t started_ns_ = 0;
  std::int64_t exec_ns_ = 0;
};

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
