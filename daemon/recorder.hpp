// The lossless per-cycle recorder's real-time half (issue 16): the loop writes one compact
// sample per cycle into a preallocated single-producer / single-consumer ring; the DDS bridge
// drains it onto jointd/record (reliable). push() copies a few hundred bytes — no allocation, no
// lock, no throw. A full ring refuses the sample and counts it (dropped()); every sample carries
// its cycle number, so a consumer sees exactly which cycles are missing: gaps are never silent.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "drivers/util/spsc_ring.hpp"
#include "protocol/record_sample.hpp"

namespace jointd::daemon {

class Recorder {
 public:
  // 2 s at 1 kHz, 8 s at 250 Hz of a consumer that does not drain (≈ 1.7 MB, allocated and
  // written once: construct it before the loop's mlockall).
  static constexpr std::size_t kCapacity = 2048;

  // The loop thread, once per cycle.
  void push(const protocol::Status& s) noexcept;
  // The consumer thread.
  bool pop(protocol::RecordSample& out) noexcept { return ring_.pop(out); }
  // Samples refused because the ring was full, since start (any thread).
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t pushed() const noexcept { return pushed_.load(std::memory_order_relaxed); }

 private:
  util::SpscRing<protocol::RecordSample, kCapacity> ring_;
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> pushed_{0};
};

}  // namespace jointd::daemon
