// What the controller publishes every cycle (jointd/status, rt/joint_states): a plain fixed-size
// snapshot the real-time thread writes into a triple buffer; the bridge converts it to DDS
// samples at its own pace (a slow or absent reader never delays the loop).
#pragma once

#include <array>
#include <cstdint>

#include "kinematics/types.hpp"
#include "protocol/controller_state.hpp"

namespace jointd::protocol {

struct JointStatus {
  double position = 0, velocity = 0, effort = 0;  // measured, through the transmission
  double setpoint_position = 0, setpoint_velocity = 0, setpoint_acceleration = 0;
  double following_error = 0;  // setpoint − measured
};

struct MotorStatus {
  double position = 0, velocity = 0, torque = 0;  // from the drive (rad, rad/s, N·m)
  double command_position = 0, command_velocity = 0, command_torque = 0;  // sent this cycle
  std::uint16_t statusword = 0;
  std::uint8_t drive_state = 0;  // cia402::PowerState
  std::uint16_t error_code = 0;  // last EMCY / 0x603F
  bool comm_fault = false;
};

struct LoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;  // cycles that started after their deadline had passed
  std::int64_t period_ns = 0;
  std::int64_t last_latency_ns = 0;  // wake-up lateness of this cycle
  std::int64_t max_latency_ns = 0;
  std::int64_t last_exec_ns = 0;  // compute time of the previous cycle
  std::int64_t max_exec_ns = 0;
  // Cartesian moves taken with the command port's plan, and planned in the cycle that took them
  // (the arm was no longer where the port planned from, or the port had one in flight).
  std::uint64_t cartesian_plans_taken = 0;
  std::uint64_t cartesian_plans_in_loop = 0;
};

struct Status {
  std::int64_t stamp_ns = 0;  // the loop's clock (CLOCK_MONOTONIC, or virtual time)
  std::uint64_t sequence = 0;
  ControllerState state = ControllerState::kUnconfigured;
  MotionState motion = MotionState::kIdle;
  FaultKind fault = FaultKind::kNone;
  int fault_joint = -1;
  double fault_value = 0;
  std::uint64_t last_command_id = 0;
  double trajectory_time = 0, trajectory_duration = 0;
  int dofs = 0;
  std::array<JointStatus, kMaxJoints> joints{};
  std::array<MotorStatus, kMaxJoints> motors{};
  LoopStats loop;
};

}  // namespace jointd::protocol
