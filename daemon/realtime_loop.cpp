#include "daemon/realtime_loop.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace jointd::daemon {

Pacer::Pacer(std::int64_t period_ns) : period_ns_(period_ns) {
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

}  // namespace jointd::daemon
