#include "drivers/util/pacer.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

#include "drivers/util/clock.hpp"

namespace jointd::util {
void sleep_until_ns(std::int64_t deadline_ns) {
  const timespec deadline{static_cast<time_t>(deadline_ns / 1'000'000'000),
                          static_cast<long>(deadline_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

Pacer::Pacer(std::int64_t period_ns, WhenBehind behind) : period_ns_(period_ns), behind_(behind) {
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
  if (t.overrun) ++overruns_;
  if (behind_ == WhenBehind::kCatchUp) {
    if (!t.overrun) sleep_until_ns(next_ns_);
    started_ns_ = t.overrun ? before : monotonic_now_ns();
    t.latency_ns = started_ns_ - next_ns_;
    next_ns_ += period_ns_;
  } else {
    if (before > next_ns_ + 10 * period_ns_) next_ns_ = before;  // far behind: restart
    sleep_until_ns(next_ns_);
    started_ns_ = monotonic_now_ns();
    t.latency_ns = started_ns_ - next_ns_;
    // The next deadline a full period after the previous one; deadlines already missed by a
    // late wake-up are skipped, not run back to back.
    next_ns_ += period_ns_ * (1 + t.latency_ns / period_ns_);
  }
  const std::int64_t us = std::max<std::int64_t>(0, t.latency_ns / 1000);
  t.start_ns = started_ns_;
  const std::int64_t bin = us < kFineBins ? us : kFineBins + (us - kFineBins) / 100;
  ++histogram_[static_cast<std::size_t>(std::min<std::int64_t>(bin, kFineBins + kCoarseBins))];
  ++cycles_;
  return t;
}

void Pacer::done() {
  exec_ns_ = monotonic_now_ns() - started_ns_;
}

void Pacer::prefault() {
  if (cycles_ == 0) histogram_.fill(0);
  sleep_until_ns(0);  // a deadline in the past returns at once
  (void)monotonic_now_ns();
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

}  // namespace jointd::util
