// The real-time thread's setup and pacing (architecture.md, threads): SCHED_FIFO at a given
// priority, memory locked, pinned to a CPU — each best effort, so an unprivileged run (tests, a
// developer's shell) still works and says what it could not get — and a pacer that sleeps to
// absolute CLOCK_MONOTONIC deadlines and measures wake-up latency, compute time and overruns.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "daemon/controller.hpp"

namespace jointd::daemon {

struct RealtimeOptions {
  int priority = 80;        // SCHED_FIFO priority; 0: stay SCHED_OTHER
  int cpu = -1;             // pin the thread to this CPU; −1: don't
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE)
};

struct RealtimeSetup {
  bool fifo = false, locked = false, pinned = false;
  std::string notes;  // what was refused and why ("SCHED_FIFO 80: Operation not permitted")
};

// Applies the options to the calling thread.
RealtimeSetup make_thread_realtime(const RealtimeOptions& options);

std::int64_t monotonic_now_ns();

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
