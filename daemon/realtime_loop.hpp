// The real-time loop's pacing (architecture.md, threads): a pacer that sleeps to absolute
// CLOCK_MONOTONIC deadlines and measures wake-up latency, compute time and overruns. The
// thread's setup (SCHED_FIFO, mlockall, CPU pin; best effort) is drivers/util/realtime_thread.
#pragma once

#include <array>
#include <cstdint>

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
  CycleTiming wait();
  void done();
  std::int64_t period_ns() const { return period_ns_; }
  // Wake-up latency distribution: 1 µs bins up to 1 ms, then 100 µs bins up to 10 ms, the last
  // bin open. Quantile q in [0, 1] in µs (the bin's upper edge), 0 before any cycle.
  double latency_quantile_us(double q) const;
  std::uint64_t cycles() const { return cycles_; }

 private:
  static constexpr int kFineBins = 1000, kCoarseBins = 90;
  std::array<std::uint64_t, kFineBins + kCoarseBins + 1> histogram_{};
  std::uint64_t cycles_ = 0;
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  std::int64_t started_ns_ = 0;
  std::int64_t exec_ns_ = 0;
};

}  // namespace jointd::daemon
