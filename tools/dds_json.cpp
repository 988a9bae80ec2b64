#include "tools/dds_json.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "drivers/cia402/power_state.hpp"
#include "protocol/command.hpp"
#include "protocol/controller_state.hpp"
#include "protocol/event.hpp"

namespace jointd::tools {

DdsCommandOptions read_dds_options(cli::Args& args) {
  DdsCommandOptions o;
  const double domain = args.number_option("--dds-domain", 0);
  if (domain < 0 || domain > 232 || std::floor(domain) != domain)
    throw cli::UsageError("--dds-domain: expected an integer in 0..232, found " +
                     json::describe(json::Value(domain)));
  o.participant.domain_id = static_cast<int>(domain);
  if (auto p = args.option("--dds-profile")) o.participant.profile_file = *p;
  o.timeout_s = args.number_option("--timeout", 3);
  if (!(o.timeout_s > 0)) throw cli::UsageError("--timeout: expected seconds > 0");
  if (auto c = args.option("--controller")) {
    if (c->empty()) throw cli::UsageError("--controller: expected a controller's name, found ''");
    o.controller = *c;
  }
  // The identity to act with: --security DIR, else $JOINTD_SECURITY (docs/dds.md, "Secured").
  if (auto d = args.option("--security")) {
    if (d->empty()) throw cli::UsageError("--security: expected a directory, found ''");
    o.participant.security_dir = *d;
  } else if (const char* env = std::getenv("JOINTD_SECURITY"); env != nullptr && *env != '\0') {
    o.participant.security_dir = env;
  }
  return o;
}

namespace {
std::string name_or_index(const std::vector<std::string>& names, std::size_t i) {
  return i < names.size() ? names[i] : std::to_string(i + 1);
}
}  // namespace

json::Value status_json(const jointd_msgs::Status& s, const protocol::ControllerInfo& info) {
  json::Value v = json::Value::object();
  v["stamp_ns"] = s.stamp_ns();
  v["sequence"] = s.sequence_number();
  v["state"] = protocol::to_string(static_cast<protocol::ControllerState>(s.state()));
  v["motion"] = protocol::to_string(static_cast<protocol::MotionState>(s.motion()));
  v["fault"] = protocol::to_string(static_cast<protocol::FaultKind>(s.fault()));
  if (s.fault_joint() >= 0) {
    v["fault_joint"] = name_or_index(info.joint_names, static_cast<std::size_t>(s.fault_joint()));
    v["fault_value"] = s.fault_value();
  }
  v["last_command_id"] = s.last_command_id();
  v["trajectory_time"] = s.trajectory_time();
  v["trajectory_duration"] = s.trajectory_duration();
  json::Value joints = json::Value::array();
  for (std::size_t j = 0; j < s.joints().size(); ++j) {
    const auto& a = s.joints()[j];
    json::Value o = json::Value::object();
    o["name"] = name_or_index(info.joint_names, j);
    o["position"] = a.position();
    o["velocity"] = a.velocity();
    o["effort"] = a.effort();
    o["setpoint_position"] = a.setpoint_position();
    o["setpoint_velocity"] = a.setpoint_velocity();
    o["setpoint_acceleration"] = a.setpoint_acceleration();
    o["following_error"] = a.following_error();
    joints.push_back(std::move(o));
  }
  v["joints"] = std::move(joints);
  json::Value motors = json::Value::array();
  for (std::size_t k = 0; k < s.motors().size(); ++k) {
    const auto& a = s.motors()[k];
    json::Value o = json::Value::object();
    o["name"] = name_or_index(info.motor_names, k);
    o["position"] = a.position();
    o["velocity"] = a.velocity();
    o["torque"] = a.torque();
    o["command_position"] = a.command_position();
    o["command_velocity"] = a.command_velocity();
    o["command_torque"] = a.command_torque();
    o["statusword"] = a.statusword();
    // A drive that stopped talking is not "operation enabled": its last word is only history.
    const std::string state(cia402::to_string(static_cast<cia402::PowerState>(a.drive_state())));
    o["drive_state"] = a.comm_fault() ? "no contact (last heard: " + state + ")" : state;
    o["error_code"] = a.error_code();
    o["comm_fault"] = a.comm_fault();
    motors.push_back(std::move(o));
  }
  v["motors"] = std::move(motors);
  json::Value loop = json::Value::object();
  loop["cycles"] = s.loop().cycles();
  loop["overruns"] = s.loop().overruns();
  loop["period_ns"] = s.loop().period_ns();
  loop["last_latency_ns"] = s.loop().last_latency_ns();
  loop["max_latency_ns"] = s.loop().max_latency_ns();
  loop["last_exec_ns"] = s.loop().last_exec_ns();
  loop["max_exec_ns"] = s.loop().max_exec_ns();
  v["loop"] = std::move(loop);
  return v;
}

json::Value event_json(const jointd_msgs::Event& e) {
  using protocol::EventKind;
  const auto kind = static_cast<EventKind>(e.kind());
  json::Value v = json::Value::object();
  v["stamp_ns"] = e.stamp_ns();
  v["kind"] = protocol::to_string(kind);
  v["text"] = e.text();
  switch (kind) {
    case EventKind::kStateChanged:
      v["from"] = protocol::to_string(static_cast<protocol::ControllerState>(e.from_state()));
      v["to"] = protocol::to_string(static_cast<protocol::ControllerState>(e.to_state()));
      break;
    case EventKind::kFault:
    case EventKind::kFaultCleared:
      v["fault"] = protocol::to_string(static_cast<protocol::FaultKind>(e.fault()));
      if (e.joint() >= 0) {
        v["joint"] = e.joint() + 1;
        v["value"] = e.value();
      }
      break;
    case EventKind::kEmergency:
      v["joint"] = e.joint() + 1;
      v["code"] = e.code();
      break;
    case EventKind::kMotionFinished:
    case EventKind::kMotionStopped:
      v["command_id"] = e.command_id();
      break;
    case EventKind::kEventsLost:
      v["lost"] = e.value();
      break;
    case EventKind::kLateCycle:
      v["late_s"] = e.value();
      break;
    case EventKind::kNodeRebooted:
      v["joint"] = e.joint() + 1;
      v["node"] = e.code();
      v["seconds"] = e.value();
      break;
    case EventKind::kParamChanged:
      v["param_index"] = e.joint();  // ControllerInfo.param_names; the text names it
      v["value"] = e.value();
      v["command_id"] = e.command_id();
      break;
  }
  return v;
}

json::Value ack_json(const jointd_msgs::CommandAck& a) {
  json::Value v = json::Value::object();
  v["id"] = a.id();
  v["accepted"] = a.accepted();
  v["code"] = protocol::to_string(static_cast<protocol::AckCode>(a.code()));
  v["reason"] = a.reason();
  // The one error shape (docs/jointctl.md): a refusal also carries its sentence as "error".
  if (!a.accepted()) v["error"] = a.reason();
  if (a.joint() >= 0) v["joint"] = a.joint() + 1;
  return v;
}

}  // namespace jointd::tools
