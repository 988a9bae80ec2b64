#include "daemon/dds/command_decode.hpp"

#include <algorithm>
#include <string_view>

#include "daemon/command_check.hpp"

namespace jointd::dds {

using protocol::AckCode;
using protocol::CommandKind;

namespace {

DecodedCommand refuse(const jointd_msgs::Command& m, std::string reason, double value = 0) {
  DecodedCommand d;
  d.refusal.id = m.id();
  d.refusal.code = AckCode::kBadShape;
  d.refusal.value = value;
  d.reason = std::move(reason);
  return d;
}

std::string count_mismatch(std::string_view what, std::size_t expected, std::size_t got) {
  return std::string(what) + ": expected " + std::to_string(expected) +
         " values (one per joint), got " + std::to_string(got);
}

}  // namespace

DecodedCommand from_msg(const jointd_msgs::Command& m, const protocol::ControllerInfo& info) {
  // set_param (8) is no Command for the ring: the bridge hands its name and value to
  // ControllerPort::set_parameter before it decodes anything else.
  if (m.kind() > static_cast<std::uint8_t>(CommandKind::kJogCartesian))
    return refuse(m,
                  "unknown command kind " + std::to_string(m.kind()) +
                      " (known: 0 enable, 1 disable, 2 move_joints, 3 jog, 4 stop, 5 quick_stop, "
                      "6 reset_fault, 7 home, 8 set_param, 9 step, 10 move_linear, "
                      "11 move_circular, 12 jog_cartesian)",
                  m.kind());
  const auto kind = static_cast<CommandKind>(m.kind());
  const std::string name(protocol::to_string(kind));
  const std::size_t n = info.joint_names.size();
  protocol::Command c;
  c.id = m.id();
  c.kind = kind;
  c.speed_scale = m.speed_scale();

  if (kind == CommandKind::kMoveJoints) {
    if (m.synchronization() > static_cast<std::uint8_t>(protocol::SyncMode::kNone))
      return refuse(m,
                    "unknown synchronization " + std::to_string(m.synchronization()) +
                        " (known: 0 time, 1 phase, 2 none)",
                    m.synchronization());
    c.synchronization = static_cast<protocol::SyncMode>(m.synchronization());
    if (m.positions().size() != n)
      return refuse(m, count_mismatch(name + " positions", n, m.positions().size()),
                    static_cast<double>(m.positions().size()));
    if (!m.velocities().empty() && m.velocities().size() != n)
      return refuse(m, count_mismatch(name + " velocities (or none)", n, m.velocities().size()),
                    static_cast<double>(m.velocities().size()));
    if (m.waypoints().size() > static_cast<std::size_t>(protocol::kMaxWaypoints))
      return refuse(m,
                    std::to_string(m.waypoints().size()) + " waypoints: at most " +
                        std::to_string(protocol::kMaxWaypoints),
                    static_cast<double>(m.waypoints().size()));
    for (std::size_t w = 0; w < m.waypoints().size(); ++w) {
      const auto& p = m.waypoints()[w].positions();
      if (p.size() != n)
        return refuse(m, count_mismatch("waypoint " + std::to_string(w + 1), n, p.size()),
                      static_cast<double>(p.size()));
      std::copy(p.begin(), p.end(), c.waypoints[w].begin());
    }
    c.waypoint_count = static_cast<int>(m.waypoints().size());
    std::copy(m.positions().begin(), m.positions().end(), c.positions.begin());
    c.has_velocities = !m.velocities().empty();
    std::copy(m.velocities().begin(), m.velocities().end(), c.velocities.begin());
    c.dofs = static_cast<int>(n);
  } else if (kind == CommandKind::kJog) {
    if (!m.positions().empty() || !m.waypoints().empty())
      return refuse(m, "jog takes velocities only (got " + std::to_string(m.positions().size()) +
                           " positions, " + std::to_string(m.waypoints().size()) + " waypoints)");
    if (m.velocities().size() != n)
      return refuse(m, count_mismatch("jog velocities", n, m.velocities().size()),
                    static_cast<double>(m.velocities().size()));
    std::copy(m.velocities().begin(), m.velocities().end(), c.velocities.begin());
    c.has_velocities = true;
    c.dofs = static_cast<int>(n);
  } else {
    if (kind == CommandKind::kStep) {
      c.step_joint = m.step_joint();
      c.step_amplitude = m.step_amplitude();
      c.step_mode = static_cast<protocol::StepMode>(m.step_mode());
      c.step_duration = m.step_duration();
    } else if (kind == CommandKind::kMoveLinear || kind == CommandKind::kMoveCircular ||
               kind == CommandKind::kJogCartesian) {
      const jointd_msgs::CartesianTarget& x = m.cartesian();
      protocol::CartesianTarget& t = c.cartesian;
      t.xyz = x.xyz();
      t.rpy = x.rpy();
      t.has_rpy = x.has_rpy();
      t.has_via = x.has_via();
      t.has_centre = x.has_centre();
      t.via = x.via();
      t.centre = x.centre();
      t.axis = x.axis();
      t.angle = x.angle();
      t.orientation_follows_path = x.orientation_follows_path();
      t.max_speed = x.max_speed();
      t.max_acceleration = x.max_acceleration();
      t.max_jerk = x.max_jerk();
      t.trapezoid = x.trapezoid();
      t.twist = x.twist();
      t.blend_radius = x.blend_radius();
      if (x.frame() > static_cast<std::uint8_t>(protocol::CartesianFrame::kTool))
        return refuse(m, "unknown Cartesian frame " + std::to_string(x.frame()) +
                             " (known: 0 base, 1 tool)",
                      x.frame());
      t.frame = static_cast<protocol::CartesianFrame>(x.frame());
      c.dofs = static_cast<int>(n);
    }
    if (!m.positions().empty() || !m.velocities().empty() || !m.waypoints().empty())
      return refuse(m, name + " takes no joint values (got " +
                           std::to_string(m.positions().size()) + " positions, " +
                           std::to_string(m.velocities().size()) + " velocities, " +
                           std::to_string(m.waypoints().size()) + " waypoints)");
  }
  // What the port checks too (finite numbers, speed scale, limits): refused here with the same
  // sentence, so a malformed sample never reaches the controller at all.
  if (std::optional<protocol::CommandAck> r = daemon::check_command(c, info)) {
    DecodedCommand d;
    d.refusal = *r;
    d.reason = daemon::describe(*r, info);
    return d;
  }
  DecodedCommand d;
  d.command = c;
  return d;
}

}  // namespace jointd::dds
