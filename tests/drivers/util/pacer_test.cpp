// The pacer against the real clock: cycles start on their deadlines (never early), a cycle that
// works past the next deadline makes that one an overrun, and the latency quantiles come from
// the cycles seen; skipping missed deadlines (a controller) against catching up on them (a
// simulation). Assertions are one-sided (a loaded machine only makes wake-ups later).
#include "drivers/util/pacer.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "drivers/util/clock.hpp"

namespace jointd::util {
namespace {

TEST(Pacer, WakesOnItsDeadlinesAndCountsOverruns) {
  constexpr std::int64_t kPeriod = 1'000'000;
  Pacer pacer(kPeriod);
  EXPECT_EQ(pacer.latency_quantile_us(0.5), 0.0);
  const std::int64_t t0 = monotonic_now_ns();
  int overruns = 0;
  for (int k = 0; k < 50; ++k) {
    const CycleTiming t = pacer.wait();
    EXPECT_GE(t.latency_ns, 0);  // never before the deadline
    overruns += t.overrun;
    if (k == 20) std::this_thread::sleep_for(std::chrono::milliseconds(3));  // work too long
    pacer.done();
  }
  // 50 deadlines 1 ms apart, the first one period after construction: never sooner.
  EXPECT_GE(monotonic_now_ns() - t0, 50 * kPeriod);
  EXPECT_GE(overruns, 1);  // the cycle after the 3 ms one started late
  EXPECT_EQ(pacer.cycles(), 50u);
  EXPECT_GT(pacer.latency_quantile_us(0.5), 0.0);
  EXPECT_LE(pacer.latency_quantile_us(0.5), pacer.latency_quantile_us(0.99));
  EXPECT_LE(pacer.latency_quantile_us(0.99), pacer.latency_quantile_us(1.0));
}

// Behind by 5 periods: a controller skips the deadlines it missed (the following cycles a
// period apart again), a simulation runs them at once, back to back, to keep to the wall clock.
TEST(Pacer, SkipsOrCatchesUpMissedDeadlines) {
  constexpr std::int64_t kPeriod = 2'000'000;
  for (const WhenBehind behind : {WhenBehind::kSkip, WhenBehind::kCatchUp}) {
    Pacer pacer(kPeriod, behind);
    (void)pacer.wait();
    std::this_thread::sleep_for(std::chrono::nanoseconds(5 * kPeriod + kPeriod / 2));  // stimulus
    const CycleTiming late = pacer.wait();
    EXPECT_TRUE(late.overrun);
    int at_once = 0;
    std::int64_t last = late.start_ns;
    for (int k = 0; k < 6; ++k) {
      const CycleTiming t = pacer.wait();
      at_once += t.overrun;
      last = t.start_ns;
    }
    if (behind == WhenBehind::kSkip) {
      // Six deadlines a period apart after the late cycle: none run early to catch up.
      EXPECT_GE(last - late.start_ns, 5 * kPeriod) << "skipped, not run back to back";
    } else {
      EXPECT_GE(at_once, 4) << "the 4 deadlines missed run at once";
    }
    EXPECT_EQ(pacer.overruns(), static_cast<std::uint64_t>(1 + at_once));
  }
}

// Sleeping to an instant: never before it; an instant passed returns at once.
TEST(Pacer, SleepUntilNeverWakesEarly) {
  const std::int64_t t = monotonic_now_ns() + 3'000'000;
  sleep_until_ns(t);
  EXPECT_GE(monotonic_now_ns(), t);
  const std::int64_t before = monotonic_now_ns();
  sleep_until_ns(0);
  EXPECT_LT(monotonic_now_ns() - before, 1'000'000'000);
}

}  // namespace
}  // namespace jointd::util
