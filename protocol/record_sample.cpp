#include "protocol/record_sample.hpp"

namespace jointd::protocol {

RecordSample record_sample(const Status& s) noexcept {
  RecordSample r;
  r.stamp_ns = s.stamp_ns;
  r.cycle = s.sequence;
  r.latency_ns = s.loop.last_latency_ns;
  r.exec_ns = s.loop.last_exec_ns;
  r.state = static_cast<std::uint8_t>(s.state);
  r.motion = static_cast<std::uint8_t>(s.motion);
  r.fault = static_cast<std::uint8_t>(s.fault);
  r.dofs = static_cast<std::uint8_t>(s.dofs < 0 ? 0 : s.dofs > kMaxJoints ? kMaxJoints : s.dofs);
  for (std::size_t j = 0; j < r.dofs; ++j) {
    const JointStatus& js = s.joints[j];
    r.joints[j] = {js.position,          js.velocity,        js.setpoint_position,
                   js.setpoint_velocity, js.setpoint_acceleration, js.following_error,
                   js.effort};
    const MotorStatus& ms = s.motors[j];
    r.motors[j] = {ms.position, ms.command_position, ms.torque, ms.command_torque, ms.statusword};
  }
  return r;
}

}  // namespace jointd::protocol
