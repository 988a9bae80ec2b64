// drivers/util/doorbell: a ring wakes the sleeper at once, a ring before the wait is never slept
// through, a wait without a ring ends at its timeout.
#include "drivers/util/doorbell.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace jointd::util {
namespace {

using namespace std::chrono;

TEST(Doorbell, WaitWithoutARingEndsAtTheTimeout) {
  Doorbell b;
  const auto t0 = steady_clock::now();
  EXPECT_FALSE(b.wait(b.ticket(), milliseconds(20)));
  EXPECT_GE(steady_clock::now() - t0, milliseconds(19));
}

TEST(Doorbell, ARingBetweenTicketAndWaitIsNotSleptThrough) {
  Doorbell b;
  const std::uint32_t t = b.ticket();
  b.ring();
  const auto t0 = steady_clock::now();
  EXPECT_TRUE(b.wait(t, seconds(10)));
  EXPECT_LT(steady_clock::now() - t0, seconds(1));
}

TEST(Doorbell, ARingWakesTheSleeper) {
  Doorbell b;
  std::atomic<bool> asleep{false}, woken{false};
  std::thread waiter([&] {
    const std::uint32_t t = b.ticket();
    asleep = true;
    woken = b.wait(t, seconds(30));
  });
  while (!asleep) std::this_thread::yield();
  const auto t0 = steady_clock::now();
  b.ring();
  waiter.join();
  EXPECT_TRUE(woken);
  EXPECT_LT(steady_clock::now() - t0, seconds(5));  // not the 30 s timeout
}

// Many rings from two threads, one waiter counting what it saw: it never sleeps while a ring
// is unseen (it ends when the last ring's ticket is reached, long before any timeout).
// The loop's way: ring(next_due_ns) says when its next ring is due; the waiter sleeps to that
// absolute instant (not a moment later), then watches until the ring comes.
TEST(Doorbell, AWaiterWakesAtTheDueInstantAndWatchesForTheRing) {
  Doorbell b;
  const auto due = steady_clock::now() + milliseconds(20);
  b.ring(duration_cast<nanoseconds>(due.time_since_epoch()).count());
  EXPECT_EQ(b.next_due_ns(), duration_cast<nanoseconds>(due.time_since_epoch()).count());
  const std::uint32_t t = b.ticket();
  EXPECT_FALSE(b.wait_until(t, due));
  const auto woke = steady_clock::now();
  EXPECT_GE(woke, due);  // never before the instant asked
  std::thread ringer([&] {
    std::this_thread::sleep_until(woke + milliseconds(5));
    b.ring();
  });
  EXPECT_TRUE(b.watch(t, steady_clock::now() + seconds(10)));
  ringer.join();
  EXPECT_FALSE(b.watch(b.ticket(), steady_clock::now() + milliseconds(1)));  // no ring: ends
}

TEST(Doorbell, NoRingIsLostUnderContention) {
  Doorbell b;
  constexpr int kRings = 20000;
  std::atomic<int> produced{0};
  std::thread waiter([&] {
    std::uint32_t t = b.ticket();
    while (produced.load() < 2 * kRings || b.ticket() != t) {
      ASSERT_TRUE(b.wait(t, seconds(10)) || produced.load() == 2 * kRings);
      t = b.ticket();
    }
  });
  const auto ringer = [&] {
    for (int i = 0; i < kRings; ++i) {
      b.ring();
      ++produced;
    }
  };
  std::thread a(ringer), c(ringer);
  a.join();
  c.join();
  b.ring();
  waiter.join();
  EXPECT_EQ(b.ticket(), static_cast<std::uint32_t>(2 * kRings + 1));
}

}  // namespace
}  // namespace jointd::util
