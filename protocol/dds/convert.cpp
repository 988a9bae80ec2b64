#include "protocol/dds/convert.hpp"

#include <algorithm>
#include <cstdio>

namespace jointd::dds {

using protocol::CommandKind;

jointd_msgs::ControllerInfo to_msg(const protocol::ControllerInfo& info) {
  jointd_msgs::ControllerInfo m;
  m.robot(info.robot);
  m.joint_names(info.joint_names);
  m.motor_names(info.motor_names);
  m.position_min(info.position_min);
  m.position_max(info.position_max);
  m.max_velocity(info.max_velocity);
  m.max_acceleration(info.max_acceleration);
  m.max_jerk(info.max_jerk);
  m.cycle_period_s(info.cycle_period_s);
  m.param_names(info.param_names);
  return m;
}

protocol::ControllerInfo from_msg(const jointd_msgs::ControllerInfo& m) {
  protocol::ControllerInfo info;
  info.robot = m.robot();
  info.joint_names = m.joint_names();
  info.motor_names = m.motor_names();
  info.position_min = m.position_min();
  info.position_max = m.position_max();
  info.max_velocity = m.max_velocity();
  info.max_acceleration = m.max_acceleration();
  info.max_jerk = m.max_jerk();
  info.cycle_period_s = m.cycle_period_s();
  info.param_names = m.param_names();
  return info;
}

jointd_msgs::ParamList to_msg(const protocol::ParamList& l) {
  jointd_msgs::ParamList m;
  m.file(l.file);
  m.version(l.version);
  for (const protocol::ParamEntry& e : l.entries) {
    jointd_msgs::Param p;
    p.name(e.name);
    p.value(e.value);
    p.unit(e.unit);
    p.at_rest_only(e.at_rest_only);
    m.params().push_back(std::move(p));
  }
  return m;
}

protocol::ParamList from_msg(const jointd_msgs::ParamList& m) {
  protocol::ParamList l;
  l.file = m.file();
  l.version = m.version();
  for (const jointd_msgs::Param& p : m.params())
    l.entries.push_back({p.name(), p.value(), p.unit(), p.at_rest_only()});
  return l;
}

namespace {
int joint_count(const protocol::Status& s) {
  return std::clamp(s.dofs, 0, kMaxJoints);
}
}  // namespace

void to_msg(const protocol::Status& s, const protocol::ControllerInfo& info,
            jointd_msgs::Status& m) {
  m.stamp_ns(s.stamp_ns);
  m.sequence_number(s.sequence);
  m.state(static_cast<std::uint8_t>(s.state));
  m.motion(static_cast<std::uint8_t>(s.motion));
  m.fault(static_cast<std::uint8_t>(s.fault));
  m.fault_joint(s.fault_joint);
  m.fault_value(s.fault_value);
  m.last_command_id(s.last_command_id);
  m.trajectory_time(s.trajectory_time);
  m.trajectory_duration(s.trajectory_duration);

  const int n = joint_count(s);
  m.joints().resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const protocol::JointStatus& a = s.joints[j];
    jointd_msgs::JointStatus& b = m.joints()[static_cast<std::size_t>(j)];
    b.position(a.position);
    b.velocity(a.velocity);
    b.effort(a.effort);
    b.setpoint_position(a.setpoint_position);
    b.setpoint_velocity(a.setpoint_velocity);
    b.setpoint_acceleration(a.setpoint_acceleration);
    b.following_error(a.following_error);
  }
  const int motors = static_cast<int>(std::min<std::size_t>(info.motor_names.size(), kMaxJoints));
  m.motors().resize(static_cast<std::size_t>(motors));
  for (int k = 0; k < motors; ++k) {
    const protocol::MotorStatus& a = s.motors[k];
    jointd_msgs::MotorStatus& b = m.motors()[static_cast<std::size_t>(k)];
    b.position(a.position);
    b.velocity(a.velocity);
    b.torque(a.torque);
    b.command_position(a.command_position);
    b.command_velocity(a.command_velocity);
    b.command_torque(a.command_torque);
    b.statusword(a.statusword);
    b.drive_state(a.drive_state);
    b.error_code(a.error_code);
    b.comm_fault(a.comm_fault);
  }
  jointd_msgs::LoopStats& l = m.loop();
  l.cycles(s.loop.cycles);
  l.overruns(s.loop.overruns);
  l.period_ns(s.loop.period_ns);
  l.last_latency_ns(s.loop.last_latency_ns);
  l.max_latency_ns(s.loop.max_latency_ns);
  l.last_exec_ns(s.loop.last_exec_ns);
  l.max_exec_ns(s.loop.max_exec_ns);
}

void to_joint_state(const protocol::Status& s, const protocol::ControllerInfo& info,
                    std::int64_t stamp_offset_ns, sensor_msgs::msg::dds_::JointState_& m) {
  const std::int64_t t = s.stamp_ns + stamp_offset_ns;
  std::int64_t sec = t / 1'000'000'000;
  std::int64_t nsec = t % 1'000'000'000;
  if (nsec < 0) {
    nsec += 1'000'000'000;
    --sec;
  }
  m.header().stamp().sec(static_cast<std::int32_t>(sec));
  m.header().stamp().nanosec(static_cast<std::uint32_t>(nsec));
  const int n = std::min(joint_count(s), static_cast<int>(info.joint_names.size()));
  const auto un = static_cast<std::size_t>(n);
  if (m.name().size() != un)
    m.name().assign(info.joint_names.begin(), info.joint_names.begin() + n);
  m.position().resize(un);
  m.velocity().resize(un);
  m.effort().resize(un);
  for (std::size_t j = 0; j < un; ++j) {
    m.position()[j] = s.joints[j].position;
    m.velocity()[j] = s.joints[j].velocity;
    m.effort()[j] = s.joints[j].effort;
  }
}

jointd_msgs::Event to_msg(const protocol::Event& e, const std::string& text) {
  jointd_msgs::Event m;
  m.stamp_ns(e.stamp_ns);
  m.kind(static_cast<std::uint8_t>(e.kind));
  m.from_state(static_cast<std::uint8_t>(e.from));
  m.to_state(static_cast<std::uint8_t>(e.to));
  m.fault(static_cast<std::uint8_t>(e.fault));
  m.joint(e.joint);
  m.value(e.value);
  m.code(e.code);
  m.command_id(e.command_id);
  m.text(text);
  return m;
}

protocol::Event from_msg(const jointd_msgs::Event& m) {
  protocol::Event e;
  e.stamp_ns = m.stamp_ns();
  e.kind = static_cast<protocol::EventKind>(m.kind());
  e.from = static_cast<protocol::ControllerState>(m.from_state());
  e.to = static_cast<protocol::ControllerState>(m.to_state());
  e.fault = static_cast<protocol::FaultKind>(m.fault());
  e.joint = m.joint();
  e.value = m.value();
  e.code = m.code();
  e.command_id = m.command_id();
  return e;
}

jointd_msgs::CommandAck to_msg(const protocol::CommandAck& a, const std::string& reason) {
  jointd_msgs::CommandAck m;
  m.id(a.id);
  m.accepted(a.accepted());
  m.code(static_cast<std::uint8_t>(a.code));
  m.joint(a.joint);
  m.value(a.value);
  m.state(a.state);
  m.detail(a.detail);
  m.reason(reason);
  return m;
}

jointd_msgs::Command to_msg(const protocol::Command& c) {
  jointd_msgs::Command m;
  const auto n = static_cast<std::size_t>(std::clamp(c.dofs, 0, kMaxJoints));
  m.id(c.id);
  m.kind(static_cast<std::uint8_t>(c.kind));
  if (c.kind == CommandKind::kMoveJoints)
    m.positions(std::vector<double>(c.positions.begin(), c.positions.begin() + n));
  if (c.kind == CommandKind::kJog || (c.kind == CommandKind::kMoveJoints && c.has_velocities))
    m.velocities(std::vector<double>(c.velocities.begin(), c.velocities.begin() + n));
  m.speed_scale(c.speed_scale);
  m.synchronization(static_cast<std::uint8_t>(c.synchronization));
  if (c.kind == CommandKind::kMoveLinear || c.kind == CommandKind::kMoveCircular ||
      c.kind == CommandKind::kJogCartesian) {
    const protocol::CartesianTarget& t = c.cartesian;
    jointd_msgs::CartesianTarget& x = m.cartesian();
    x.xyz(t.xyz);
    x.rpy(t.rpy);
    x.has_rpy(t.has_rpy);
    x.has_via(t.has_via);
    x.has_centre(t.has_centre);
    x.via(t.via);
    x.centre(t.centre);
    x.axis(t.axis);
    x.angle(t.angle);
    x.orientation_follows_path(t.orientation_follows_path);
    x.max_speed(t.max_speed);
    x.max_acceleration(t.max_acceleration);
    x.max_jerk(t.max_jerk);
    x.trapezoid(t.trapezoid);
    x.twist(t.twist);
    x.blend_radius(t.blend_radius);
    x.frame(static_cast<std::uint8_t>(t.frame));
  }
  if (c.kind == CommandKind::kMoveJoints) {
    const int w = std::clamp(c.waypoint_count, 0, protocol::kMaxWaypoints);
    for (int i = 0; i < w; ++i) {
      jointd_msgs::Waypoint wp;
      wp.positions(std::vector<double>(c.waypoints[i].begin(), c.waypoints[i].begin() + n));
      m.waypoints().push_back(std::move(wp));
    }
  }
  if (c.kind == CommandKind::kStep) {
    m.step_joint(c.step_joint);
    m.step_amplitude(c.step_amplitude);
    m.step_mode(static_cast<std::uint8_t>(c.step_mode));
    m.step_duration(c.step_duration);
  }
  return m;
}

}  // namespace jointd::dds
