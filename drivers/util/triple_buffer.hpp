// Latest-value hand-off between one writer (the real-time thread) and one reader: the writer
// never waits and never fails, the reader gets the newest complete value or nothing new. Three
// slots: one the writer fills, one ready, one the reader holds; publishing and taking swap
// indices atomically.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace jointd::util {

template <typename T>
class TripleBuffer {
 public:
  // Writer side: fill the slot, then publish it.
  T& write_slot() { return slots_[write_]; }
  void publish() {
    const std::uint8_t prev =
        ready_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = prev & kIndex;
  }

  // Reader side: true if a value newer than the last one taken was published.
  bool take(T& out) {
    if ((ready_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    const std::uint8_t prev = ready_.exchange(read_, std::memory_order_acq_rel);
    read_ = prev & kIndex;
    out = slots_[read_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t write_ = 0, read_ = 1;
  alignas(64) std::atomic<std::uint8_t> ready_{2};
};

}  // namespace jointd::util
