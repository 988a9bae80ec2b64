#include "daemon/check_config.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <string>
#include <vector>

#include "controller_config/controller_config.hpp"
#include "controller_config/units_table.hpp"
#include "daemon/startup.hpp"
#include "drivers/canopen/emcy.hpp"
#include "kinematics/transmission/transmission_limits.hpp"
#include "protocol/dds/security.hpp"

namespace jointd::daemon {

namespace {

constexpr double kDeg = 180.0 / M_PI;

void print_joint_limits(std::ostream& out, const kin::Model& model) {
  out << "robot " << model.name << ": " << model.nq << " joints\n";
  out << "  joint            range                      velocity   acceleration  jerk        "
         "effort\n";
  for (const kin::Joint& j : model.joints) {
    const bool rev = j.type == kin::JointType::kRevolute;
    const double s = rev ? kDeg : 1.0;
    const char* u = rev ? "deg" : "m";
    out << "  " << std::left << std::setw(16) << j.name << std::right << std::fixed
        << std::setprecision(2) << std::setw(9) << j.limits.position_min * s << " .. "
        << std::setw(8) << j.limits.position_max * s << " " << std::setw(3) << u << "   "
        << std::setw(9) << j.limits.velocity * s << "  " << std::setw(12)
        << j.limits.acceleration * s << "  " << std::setw(10) << j.limits.jerk * s << "  "
        << std::setw(9) << j.limits.effort << '\n';
  }
  for (const kin::CoupledLimit& c : model.coupled_limits)
    out << "  coupled limit " << c.name << ": [" << c.min * kDeg << ", " << c.max * kDeg
        << "] deg\n";
  const kin::ToolLimits& t = model.tool_limits;
  out << "tool limits (Cartesian moves; tool: limits:): speed " << std::defaultfloat << t.speed
      << " m/s, acceleration " << t.acceleration << " m/s^2, jerk " << t.jerk
      << " m/s^3; turning " << std::fixed << std::setprecision(2) << t.angular_speed * kDeg
      << " deg/s, " << t.angular_acceleration * kDeg << " deg/s^2, " << t.angular_jerk * kDeg
      << " deg/s^3\n";
}

void print_motor_limits(std::ostream& out, const kin::Model& model,
                        const transmission::Transmission& t) {
  const auto derived = transmission::joint_limits_from_motors(t, model);
  if (!derived) return;
  out << "joint limits the motors guarantee through the transmission (all joints at once):\n";
  out << "  joint            velocity (limit / motors)     effort (limit / motors)\n";
  for (int i = 0; i < model.nq; ++i) {
    const kin::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const double s = j.type == kin::JointType::kRevolute ? kDeg : 1.0;
    out << "  " << std::left << std::setw(16) << j.name << std::right << std::setw(9)
        << j.limits.velocity * s << " / " << std::setw(9) << derived->velocity[i] * s
        << "         " << std::setw(9) << j.limits.effort << " / " << std::setw(9)
        << derived->effort[i] << '\n';
  }
}

// The controller's view: which drive turns which motor in which mode, and the safety limits.
void print_controller(std::ostream& out, const ControllerConfig& c) {
  out << "controller: cycle " << c.period * 1e3 << " ms, feed-forward " << c.feedforward
      << ", enable timeout " << c.enable_timeout << " s\n";
  out << "  motor            drive (bus, node)            mode   following error limit\n";
  for (int m = 0; m < c.robot.nq; ++m) {
    const auto k = static_cast<std::size_t>(m);
    const DriveBinding& d = c.drives[k];
    const auto& node = c.canopen.buses[d.bus].nodes[d.node];
    const std::string motor =
        k < c.drive_train.motors.size() && !c.drive_train.motors[k].name.empty()
            ? c.drive_train.motors[k].name
            : c.robot.joints[k].name;
    const std::string_view mode =
        d.valve ? cia408::to_string(c.canopen.valves[d.bus][d.node]->mode)
        : c.mode[k] == control::servo::AxisMode::kPosition ? "csp"
        : c.mode[k] == control::servo::AxisMode::kVelocity ? "csv"
                                                            : "cst";
    const bool rev = c.robot.joints[k].type == kin::JointType::kRevolute;
    out << "  " << std::left << std::setw(16) << motor << std::setw(29)
        << (node.name + " (" + c.canopen.buses[d.bus].name + ", " + std::to_string(node.id) + ")")
        << std::setw(7) << mode << ' ' << std::right << std::setprecision(3)
        << c.supervisor.following_error[k] * (rev ? kDeg : 1.0) << (rev ? " deg" : " m") << '\n';
  }
  out << "  position margin " << c.supervisor.position_margin << ", velocity margin "
      << c.supervisor.velocity_margin * 100 << " %, " << c.supervisor.max_consecutive_overruns
      << " consecutive overruns or " << c.supervisor.max_cycle_gap * 1e3
      << " ms without a cycle fault\n";
  out << "fault reactions (safety.reactions):\n";
  for (std::size_t k = 1; k < control::safety::kFaultKindCount; ++k) {
    const auto kind = static_cast<control::safety::FaultKind>(k);
    out << "  " << std::left << std::setw(17) << control::safety::to_string(kind) << std::right
        << control::safety::describe(c.reactions[kind]) << '\n';
  }
  for (std::size_t k = 0; k < c.drive_fault_by_emcy_class.size(); ++k)
    if (c.drive_fault_by_emcy_class[k])
      out << "    drive_fault of EMCY class "
          << canopen::to_string(static_cast<canopen::EmcyClass>(k)) << ": "
          << control::safety::describe(*c.drive_fault_by_emcy_class[k]) << '\n';
  for (std::size_t k = 1; k < control::safety::kFaultKindCount; ++k)
    for (int m = 0; m < c.robot.nq; ++m)
      if (const auto& r = c.reaction_by_drive[k][static_cast<std::size_t>(m)]) {
        const DriveBinding& d = c.drives[static_cast<std::size_t>(m)];
        out << "    " << control::safety::to_string(static_cast<control::safety::FaultKind>(k))
            << " of drive " << c.canopen.buses[d.bus].nodes[d.node].name << ": "
            << control::safety::describe(*r) << '\n';
      }
  out << "  a drive that cannot follow (silent, in fault) stops on its own quick-stop ramp\n";
  for (int m = 0; m < c.robot.nq; ++m) {
    const DriveBinding& d = c.drives[static_cast<std::size_t>(m)];
    const cia402::DriveConfig& dc = c.canopen.drives[d.bus][d.node];
    if (dc.quick_stop_deceleration)
      out << "    " << c.canopen.buses[d.bus].nodes[d.node].name << ": 0x6085 "
          << *dc.quick_stop_deceleration << " rad/s^2 (motor), 0x605A "
          << (dc.quick_stop_option ? *dc.quick_stop_option : 0) << '\n';
  }
}

// Which DDS mode the daemon would run in; a security directory is checked as starting checks it.
void print_dds_mode(std::ostream& out, const CheckConfigOptions& o, const std::string& robot,
                    std::vector<std::string>& refusals) {
  if (!o.dds) {
    out << "DDS: off (--no-dds)\n";
    return;
  }
  out << "DDS: domain " << o.dds_domain << ", controller " << (o.name.empty() ? robot : o.name)
      << (o.name.empty() ? " (the robot's name; --name to change)" : "") << ", "
      << (o.dds_profile.empty() ? "loopback only" : "profile " + o.dds_profile) << '\n';
  if (o.security_dir.empty()) {
    out << "  security: unsecured (the default): any process that joins the domain may command "
           "the arm; --security DIR authenticates, access-controls and encrypts\n";
    return;
  }
  try {
    const dds::SecurityFiles f = dds::load_security_dir(o.security_dir);
    out << "  security: secured with " << f.dir << " as " << f.subject
        << " (PKI-DH authentication, Access-Permissions, AES-GCM-GMAC): files present, key "
           "owner-only, governance and permissions S/MIME; signatures, chains and validity are "
           "checked by Fast DDS at start\n";
  } catch (const dds::SecurityError& e) {
    out << "  security: secured with " << o.security_dir << ", refused\n";
    refusals.push_back(e.what());
  }
}

}  // namespace

int check_config(const CheckConfigOptions& options, std::ostream& out, std::ostream& err) {
  try {
    StartupOptions so;
    so.config = options.config_file;
    so.bus_uri = options.bus_uri;
    so.in_process_rig = options.in_process_rig;
    const Startup start = prepare_startup(so);  // what starting runs, nothing less
    const ControllerConfig& c = start.config;
    print_joint_limits(out, c.robot);
    if (!c.has_transmission)
      out << "no transmission: section (motors are the joints)\n";
    else
      print_motor_limits(out, c.robot, c.drive_train);
    print_units_table(out, joint_units(c));
    out << start.bus_budget;
    print_controller(out, c);
    print_servo_gains(out, start.gains);
    std::vector<std::string> refusals = start.refusals;
    print_dds_mode(out, options, c.robot.name, refusals);
    if (start.in_process) {
      out << "drives: served by the in-process rig\n";
      for (const std::string& note : start.rig_notes) out << "  " << note << '\n';
    } else {
      out << "not checked here (only the drives can answer, at boot): each drive's presence, "
             "device type (0x1000), identity (0x1018), that it takes the SDO writes and PDO "
             "mappings above, and that its scaling matches the motor\n";
    }
    if (!refusals.empty()) {
      for (const std::string& r : refusals) err << r << '\n';
      err << "configuration refused: " << refusals.size() << " problem(s)\n";
      return 2;
    }
    out << "configuration ok\n";
    return 0;
  } catch (const config::ConfigError& e) {
    err << e.what() << '\n';
    return 2;
  }
}

}  // namespace jointd::daemon
