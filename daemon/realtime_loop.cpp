#include "daemon/realtime_loop.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace jointd::daemon {

Pacer::Pacer(std::int64_t period_ns) : period_ns_(period_ns) {
  restart();
}

void Pacer::restart() {
  next_ns_ = monotonic_now_ns() + period_ns_;
}

CycleTiming Pacer::wait() {
  CycleTiming t;
  t.exec_ns = exec_ns_;
  const std::int64_t before = monotonic_now_ns();
  t.overrun = before > next_ns_;
  if (before > next_ns_ + 10 * period_ns_) next_ns_ = before;  // far behind: restart
  timespec deadline{static_cast<time_t>(next_ns_ / 1'000'000'000),
                    static_cast<long>(next_ns_ % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  started_ns_ = monotonic_now_ns();
  t.latency_ns = started_ns_ - next_ns_;
  // The next deadline a full period after the previous one; deadlines already missed by a late
  // wake-up are skipped, not run back to back (a burst of cycles helps no drive).
  next_ns_ += period_ns_ * (1 + t.latency_ns / period_ns_);
  const std::int64_t us = std::max<std::int64_t>(0, t.latency_ns / 1000);
  const std::int64_t bin = us < kFineBins ? us : kFineBins + (us - kFineBins) / 100;
  ++histogram_[static_cast<std::size_t>(std::min<std::int64_t>(bin, kFineBins + kCoarseBins))];
  ++cycles_;
  return t;
}

double Pacer::latency_quantile_us(double q) const {
  if (cycles_ == 0) return 0;
  const auto need = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(cycles_)));
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < histogram_.size(); ++b) {
    seen += histogram_[b];
    if (seen >= need && seen > 0) {
      const auto i = static_cast<double>(b);
      return b < kFineBins ? i + 1 : kFineBins + (i - kFineBins + 1) * 100;
    }
  }
  return kFineBins + kCoarseBins * 100.0;
}

void Pacer::done() {
  exec_ns_ = monotonic_now_ns() - started_ns_;
}

namespace {

// Writes every page of a stack frame this big, so the loop's deepest calls later find their
// stack pages present (and, after mlockall(MCL_FUTURE), locked). Not inlined: the frame must
// be real.
[[gnu::noinline]] void prefault_stack() {
  volatile unsigned char frame[kStackPrefaultBytes];
  for (std::size_t i = 0; i < sizeof frame; i += 4096) frame[i] = 0;
  frame[sizeof frame - 1] = 0;
}

}  // namespace

RealtimeSetup prepare_loop_thread(const RealtimeOptions& options, Pacer& pacer) {
  const RealtimeSetup setup = make_thread_realtime(options);
  prefault_stack();
  // The pacer's histogram (heap) written, and the calls of wait() made once: clock_gettime and
  // clock_nanosleep (a deadline in the past returns at once).
  if (pacer.cycles_ == 0) pacer.histogram_.fill(0);
  timespec past{0, 0};
  (void)clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &past, nullptr);
  (void)monotonic_now_ns();
  pacer.restart();
  return setup;
}

std::string describe(const RealtimeOptions& asked, const RealtimeSetup& got) {
  std::string s = "real-time thread: ";
  if (asked.priority == 0)
    s += "normal scheduling (--rt-priority 0: SCHED_OTHER, no real-time priority)";
  else if (got.fifo)
    s += "SCHED_FIFO " + std::to_string(asked.priority);
  else
    s += "normal scheduling (SCHED_FIFO refused)";
  if (got.locked) s += ", memory locked";
  if (got.pinned) s += ", pinned to CPU " + std::to_string(asked.cpu);
  if (!got.notes.empty()) s += "; running without: " + got.notes;
  return s;
}

}  // namespace jointd::daemon
