// One cycle as the per-cycle recorder keeps it (jointd/record, docs/dds.md): the loop's ring
// holds these (daemon/recorder.hpp), the bridge sends them in batches, jointctl record reads them.
#pragma once

#include <array>
#include <cstdint>

#include "protocol/status.hpp"

namespace jointd::protocol {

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

}  // namespace jointd::protocol
