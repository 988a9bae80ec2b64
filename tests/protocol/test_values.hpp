// Protocol values for the tests: a three-joint arm's info, and snapshots whose every number
// says where it came from.
#pragma once

#include <cstdint>

#include "protocol/controller_port.hpp"
#include "protocol/status.hpp"

namespace jointd::test {

inline protocol::ControllerInfo three_joint_info() {
  protocol::ControllerInfo i;
  i.robot = "test3";
  i.joint_names = {"waist", "shoulder", "elbow"};
  i.motor_names = {"m_waist", "m_shoulder", "m_elbow"};
  i.position_min = {-2.0, -1.5, -2.5};
  i.position_max = {2.0, 1.5, 2.5};
  i.max_velocity = {1.0, 1.0, 2.0};
  i.max_acceleration = {5, 5, 5};
  i.max_jerk = {50, 50, 50};
  i.cycle_period_s = 0.004;
  return i;
}

// A snapshot whose every number says where it came from (joint j: position 1 + j/10 + k/1000).
inline protocol::Status numbered_status(std::uint64_t k, int dofs = 3) {
  protocol::Status s;
  s.stamp_ns = 1'000'000'000 + static_cast<std::int64_t>(k) * 4'000'000;
  s.sequence = k;
  s.state = protocol::ControllerState::kActive;
  s.motion = protocol::MotionState::kMoving;
  s.dofs = dofs;
  for (int j = 0; j < dofs; ++j) {
    s.joints[j].position = 1 + j / 10.0 + static_cast<double>(k) / 1000;
    s.joints[j].velocity = -j - 0.5;
    s.joints[j].effort = 10.0 * j;
    s.joints[j].following_error = 1e-4 * j;
    s.motors[j].position = 100.0 * j;
    s.motors[j].statusword = 0x0237;
    s.motors[j].drive_state = 4;  // operation enabled
  }
  s.loop.cycles = k;
  s.loop.max_latency_ns = 12345;
  return s;
}

}  // namespace jointd::test
