// Fixed-rate cycles on absolute CLOCK_MONOTONIC deadlines (clock_nanosleep, TIMER_ABSTIME), with
// the wake-up latency, compute time and overruns measured: jointd's real-time loop, jointsim's
// and the rig's wall-clock pacing, and the tests that drive a master against another process.
// What a late cycle does depends on who runs: a controller skips the deadlines it missed (a
// burst of cycles helps no drive), a simulation catches up (its time must keep to the wall's).
#pragma once

#include <array>
#include <cstdint>

namespace jointd::util {

struct CycleTiming {
  std::int64_t latency_ns = 0;  // wake-up lateness (an overrun: how late the cycle began)
  std::int64_t exec_ns = 0;     // compute time of the previous cycle
  bool overrun = false;         // the deadline had passed before the cycle started
  std::int64_t start_ns = 0;    // when the cycle began (CLOCK_MONOTONIC ns)
};

// Sleeps to an absolute CLOCK_MONOTONIC instant (at once if it has passed; EINTR resumed).
void sleep_until_ns(std::int64_t deadline_ns);

enum class WhenBehind {
  kSkip,     // the next deadline a whole period after the last wake; far behind (10
             // periods), the schedule restarts from now
  kCatchUp,  // every deadline kept: a late cycle runs at once, until on time again
};

class Pacer {
 public:
  explicit Pacer(std::int64_t period_ns, WhenBehind behind = WhenBehind::kSkip);
  // The schedule starts over: the next deadline one period from now.
  void restart();
  // Sleeps to the next deadline (kCatchUp: not when it has passed) and reports the cycle.
  CycleTiming wait();
  // The end of the cycle's work (for the compute time).
  void done();
  // The calls wait() makes, made once, and the histogram written: before a real-time loop's
  // first deadline, so that its first cycle finds them paged in.
  void prefault();
  std::int64_t period_ns() const { return period_ns_; }
  // The deadline the next wait() sleeps to (CLOCK_MONOTONIC ns).
  std::int64_t next_deadline_ns() const { return next_ns_; }
  // Wake-up latency distribution: 1 µs bins up to 1 ms, then 100 µs bins up to 10 ms, the last
  // bin open. Quantile q in [0, 1] in µs (the bin's upper edge), 0 before any cycle.
  double latency_quantile_us(double q) const;
  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t overruns() const { return overruns_; }

 private:
  static constexpr int kFineBins = 1000, kCoarseBins = 90;
  std::array<std::uint64_t, kFineBins + kCoarseBins + 1> histogram_{};
  std::uint64_t cycles_ = 0, overruns_ = 0;
  std::int64_t period_ns_;
  WhenBehind behind_;
  std::int64_t next_ns_ = 0;
  std::int64_t started_ns_ = 0;
  std::int64_t exec_ns_ = 0;
};

}  // namespace jointd::util
