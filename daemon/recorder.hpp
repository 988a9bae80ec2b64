// The lossless per-cycle recorder's real-time half (issue 16): the loop writes one compact
// sample per cycle into a preallocated single-producer / single-consumer ring; the DDS bridge
// drains it onto jointd/record (reliable). push() copies a few hundred bytes — no allocation, no
// lock, no throw. A full ring refuses the sample and counts it (dropped()); every sample carries
// its cycle number, so a consumer sees exactly which cycles are missing: gaps are never silent.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "daemon/api/status.hpp"
#include "drivers/util/spsc_ring.hpp"

namespace jointd::daemon {

struct RecordedJoint {
  double position = 0, velocity = 0;  // measured q, q̇
  double setpoint_position = 0, setpoint_velocity = 0, setpoint_acceleration = 0;
  double following_error = 0;  // setpoint − measured
  double effort = 0;           // at the joint, through the transmission (N·m or N)
};

struct RecordedMotor {
  double position = 0, position_command = 0;  // φ from the drive, φ_d sent this cycle
  double torque = 0, torque_command = 0;      // measured; torque (or valve) command
  std::uint16_t statusword = 0;
};

struct RecordSample {
  std::int64_t stamp_ns = 0;  // the loop's clock
  std::uint64_t cycle = 0;    // Status::sequence: consecutive cycles differ by exactly 1
  std::int64_t latency_ns = 0, exec_ns = 0;  // this cycle's wake-up lateness, last compute time
  std::uint8_t state = 0, motion = 0, fault = 0;  // ControllerState, MotionState, FaultKind
  std::uint8_t dofs = 0;
  std::array<RecordedJoint, kMaxJoints> joints{};
  std::array<RecordedMotor, kMaxJoints> motors{};
};

// The snapshot's recorded part.
RecordSample record_sample(const Status& s) noexcept;

class Recorder {
 public:
  // 2 s at 1 kHz, 8 s at 250 Hz of a consumer that does not drain (≈ 1.7 MB, allocated and
  // written once: construct it before the loop's mlockall).
  static constexpr std::size_t kCapacity = 2048;

  // The loop thread, once per cycle.
  void push(const Status& s) noexcept;
  // The consumer thread.
  bool pop(RecordSample& out) noexcept { return ring_.pop(out); }
  // Samples refused because the ring was full, since start (any thread).
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t pushed() const noexcept { return pushed_.load(std::memory_order_relaxed); }

 private:
  util::SpscRing<RecordSample, kCapacity> ring_;
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> pushed_{0};
};

}  // namespace jointd::daemon
