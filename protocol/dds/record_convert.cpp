#include "protocol/dds/record_convert.hpp"

#include <algorithm>

namespace jointd::dds {

void append(const protocol::RecordSample& s, jointd_msgs::RecordBatch& batch) {
  jointd_msgs::RecordSample m;
  m.stamp_ns(s.stamp_ns);
  m.cycle(s.cycle);
  m.latency_ns(s.latency_ns);
  m.exec_ns(s.exec_ns);
  m.state(s.state);
  m.motion(s.motion);
  m.fault(s.fault);
  m.joints().resize(s.dofs);
  m.motors().resize(s.dofs);
  for (std::size_t j = 0; j < s.dofs; ++j) {
    const protocol::RecordedJoint& a = s.joints[j];
    jointd_msgs::RecordJoint& b = m.joints()[j];
    b.position(a.position);
    b.velocity(a.velocity);
    b.setpoint_position(a.setpoint_position);
    b.setpoint_velocity(a.setpoint_velocity);
    b.setpoint_acceleration(a.setpoint_acceleration);
    b.following_error(a.following_error);
    b.effort(a.effort);
    const protocol::RecordedMotor& c = s.motors[j];
    jointd_msgs::RecordMotor& d = m.motors()[j];
    d.position(c.position);
    d.position_command(c.position_command);
    d.torque(c.torque);
    d.torque_command(c.torque_command);
    d.statusword(c.statusword);
  }
  batch.samples().push_back(std::move(m));
}

protocol::RecordSample from_msg(const jointd_msgs::RecordSample& m) {
  protocol::RecordSample s;
  s.stamp_ns = m.stamp_ns();
  s.cycle = m.cycle();
  s.latency_ns = m.latency_ns();
  s.exec_ns = m.exec_ns();
  s.state = m.state();
  s.motion = m.motion();
  s.fault = m.fault();
  const std::size_t n =
      std::min({m.joints().size(), m.motors().size(), static_cast<std::size_t>(kMaxJoints)});
  s.dofs = static_cast<std::uint8_t>(n);
  for (std::size_t j = 0; j < n; ++j) {
    const jointd_msgs::RecordJoint& a = m.joints()[j];
    s.joints[j] = {a.position(),          a.velocity(),        a.setpoint_position(),
                   a.setpoint_velocity(), a.setpoint_acceleration(), a.following_error(),
                   a.effort()};
    const jointd_msgs::RecordMotor& b = m.motors()[j];
    s.motors[j] = {b.position(), b.position_command(), b.torque(), b.torque_command(),
                   b.statusword()};
  }
  return s;
}

}  // namespace jointd::dds
