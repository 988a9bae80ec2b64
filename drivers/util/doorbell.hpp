// One thread (the DDS bridge) sleeps until another (the real-time loop, Fast DDS's listener)
// has news for it. ring() never blocks, never allocates and takes no lock: an atomic increment,
// and one FUTEX_WAKE system call only while the sleeper is actually asleep. Several threads may
// ring; one thread waits. A waiter that knows when the next ring is due (the loop rings once per
// period, and says when the next is due) may wake when the ringer does and watch for the ring
// without sleeping (watch()): it then sees the ring at once instead of being woken by the kernel
// (≈ 30-50 µs for an idle vCPU here), at the cost of the CPU time it watches.
#pragma once

#include <linux/futex.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <ctime>

namespace jointd::util {

// One pause of a busy-waiting thread (x86 PAUSE, Arm YIELD): lets the other hyperthread run and
// spares the memory bus while it watches a flag.
inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

class Doorbell {
 public:
  // Any thread: there is news. Wakes the waiter if it sleeps.
  void ring() noexcept {
    rings_.fetch_add(1, std::memory_order_seq_cst);
    if (sleeping_.load(std::memory_order_seq_cst) != 0)
      (void)syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&rings_), FUTEX_WAKE_PRIVATE,
                    INT_MAX, nullptr, nullptr, 0);
  }

  // ring(), saying when the ringer's next ring is due (CLOCK_MONOTONIC ns, steady_clock's): a
  // periodic ringer (the loop) gives its next deadline, so the waiter can wake at that very
  // instant — the same timer expiry as the ringer's — and watch() for the ring.
  void ring(std::int64_t next_due_ns) noexcept {
    next_due_ns_.store(next_due_ns, std::memory_order_relaxed);
    ring();
  }
  // The next_due_ns of the last ring(next_due_ns); 0 before any.
  std::int64_t next_due_ns() const noexcept { return next_due_ns_.load(std::memory_order_relaxed); }

  // The waiter: take a ticket BEFORE looking for news, then wait(ticket, ...) after — a ring in
  // between makes wait() return at once, so no news is ever slept through.
  std::uint32_t ticket() const noexcept { return rings_.load(std::memory_order_seq_cst); }

  // Sleeps until a ring after `ticket`, or the timeout. True if rung. A futex wait can end
  // early without a ring (a signal, a spurious wake-up): it sleeps again for what is left, so
  // false means the whole timeout passed.
  bool wait(std::uint32_t ticket, std::chrono::nanoseconds timeout) noexcept {
    return wait_until(ticket, std::chrono::steady_clock::now() + timeout);
  }

  // Watches for a ring after `ticket` without sleeping until `until`: true if rung. The ringer
  // then makes no system call (nobody sleeps). Keep the window short: it holds a CPU.
  bool watch(std::uint32_t ticket, std::chrono::steady_clock::time_point until) const noexcept {
    for (;;) {
      if (rings_.load(std::memory_order_acquire) != ticket) return true;
      if (std::chrono::steady_clock::now() >= until) return false;
      // The ringer may have been woken onto this very CPU: give it the CPU (a non-real-time
      // ringer would otherwise wait for this watch to end); a few hundred ns when it is not.
      sched_yield();
    }
  }

  // wait() to an absolute deadline.
  bool wait_until(std::uint32_t ticket, std::chrono::steady_clock::time_point deadline) noexcept {
    if (rings_.load(std::memory_order_seq_cst) != ticket) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    sleeping_.fetch_add(1, std::memory_order_seq_cst);
    // An absolute CLOCK_MONOTONIC timeout (FUTEX_WAIT_BITSET): the timer expires at the very
    // instant asked, as the loop's clock_nanosleep does, not "now + what was left" a little later.
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        deadline.time_since_epoch()).count();
    const timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
    for (;;) {
      // The kernel compares rings_ with ticket atomically: a ring after the load below makes
      // the wait return EAGAIN at once.
      if (rings_.load(std::memory_order_seq_cst) != ticket ||
          std::chrono::steady_clock::now() >= deadline)
        break;
      (void)syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&rings_), FUTEX_WAIT_BITSET_PRIVATE,
                    ticket, &ts, nullptr, FUTEX_BITSET_MATCH_ANY);
    }
    sleeping_.fetch_sub(1, std::memory_order_seq_cst);
    return rings_.load(std::memory_order_seq_cst) != ticket;
  }

 private:
  static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t) &&
                    std::atomic<std::uint32_t>::is_always_lock_free,
                "the futex word is the atomic itself");
  alignas(64) std::atomic<std::uint32_t> rings_{0};
  std::atomic<std::uint32_t> sleeping_{0};
  std::atomic<std::int64_t> next_due_ns_{0};
};

}  // namespace jointd::util
