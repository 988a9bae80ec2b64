#include "protocol/event.hpp"

#include <cstdio>

#include "drivers/canopen/emcy.hpp"
#include "drivers/cia408/objects.hpp"
#include "protocol/controller_port.hpp"

namespace jointd::protocol {

std::string_view to_string(EventKind k) {
  switch (k) {
    case EventKind::kStateChanged:
      return "state_changed";
    case EventKind::kFault:
      return "fault";
    case EventKind::kFaultCleared:
      return "fault_cleared";
    case EventKind::kEmergency:
      return "emergency";
    case EventKind::kMotionFinished:
      return "motion_finished";
    case EventKind::kEventsLost:
      return "events_lost";
    case EventKind::kLateCycle:
      return "late_cycle";
    case EventKind::kNodeRebooted:
      return "node_rebooted";
    case EventKind::kParamChanged:
      return "param_changed";
    case EventKind::kMotionStopped:
      return "motion_stopped";
  }
  return "unknown";
}

namespace {

std::string joint_name(int j, const ControllerInfo& info) {
  std::string s = "joint " + std::to_string(j + 1);
  if (j >= 0 && j < static_cast<int>(info.joint_names.size()))
    s += " (" + info.joint_names[static_cast<std::size_t>(j)] + ")";
  return s;
}

std::string stop_text(const Event& e) {
  if (e.category == kNoCategory) return "";
  if (e.category == 0) return ", stop category 0 (power off)";
  if (e.at_rest)
    return ", stop category " + std::to_string(e.category) +
           (e.category == 1 ? " (at rest: power off)" : " (at rest: holding)");
  return ", stop category " + std::to_string(e.category) +
         (e.path ? " on the path" : " by the drives' quick stop");
}

// ": code 0x8130 (communication (0x81xx))", and what it means on a valve where that is known
// (": code 0xFF01 (device specific (0xFFxx): supply pressure low)").
std::string emcy_code_text(const Event& e, const ControllerInfo& info) {
  const auto code = static_cast<std::uint16_t>(e.code);
  std::string meaning(canopen::to_string(canopen::emcy_class(code)));
  const bool valve = e.joint >= 0 && e.joint < static_cast<int>(info.motor_profiles.size()) &&
                     info.motor_profiles[static_cast<std::size_t>(e.joint)] == 408;
  if (valve && !cia408::emcy_text(code).empty()) meaning += ": " + std::string(cia408::emcy_text(code));
  char buf[48];
  std::snprintf(buf, sizeof buf, ": code 0x%04X (", static_cast<unsigned>(code));
  return buf + meaning + ")";
}

std::string fault_text(const Event& e, const ControllerInfo& info) {
  char buf[200];
  std::string s = "fault " + std::string(to_string(e.fault));
  if (e.fault == FaultKind::kPositionLimit && e.coupled >= 0 &&
      e.coupled < static_cast<int>(info.coupled_limits.size())) {
    const CoupledLimitInfo& l = info.coupled_limits[static_cast<std::size_t>(e.coupled)];
    std::snprintf(buf, sizeof buf, ": coupled limit %s %.6g outside [%.6g, %.6g]", l.name.c_str(),
                  e.value, l.min, l.max);
    return s + buf;
  }
  if (e.joint >= 0) s += " on " + joint_name(e.joint, info);
  switch (e.fault) {
    case FaultKind::kDriveFault:
    case FaultKind::kPressureLoss:
      return s + emcy_code_text(e, info);
    case FaultKind::kPositionLimit:
      if (e.joint >= 0 && e.joint < static_cast<int>(info.position_min.size())) {
        const auto j = static_cast<std::size_t>(e.joint);
        std::snprintf(buf, sizeof buf, ": %.6g outside [%.6g, %.6g]", e.value,
                      info.position_min[j], info.position_max[j]);
        return s + buf;
      }
      break;
    case FaultKind::kVelocityLimit:
      if (e.joint >= 0 && e.joint < static_cast<int>(info.max_velocity.size())) {
        std::snprintf(buf, sizeof buf, ": speed %.6g, limit %.6g", e.value,
                      info.max_velocity[static_cast<std::size_t>(e.joint)]);
        return s + buf;
      }
      break;
    case FaultKind::kOverrun:
      std::snprintf(buf, sizeof buf, e.value < 1.0 ? ": %.3f s without a cycle" : ": %.0f late cycles in a row",
                    e.value);
      return s + buf;
    case FaultKind::kCommunication:
    case FaultKind::kQuickStop:
    case FaultKind::kNone:
      return s;
    default:
      break;
  }
  std::snprintf(buf, sizeof buf, ": %.6g", e.value);
  return s + buf;
}

}  // namespace

std::string describe(const Event& e, const ControllerInfo& info) {
  char buf[160];
  switch (e.kind) {
    case EventKind::kStateChanged:
      std::snprintf(buf, sizeof buf, "state %s -> %s", std::string(to_string(e.from)).c_str(),
                    std::string(to_string(e.to)).c_str());
      break;
    case EventKind::kFault:
      return fault_text(e, info) + stop_text(e);
    case EventKind::kFaultCleared:
      std::snprintf(buf, sizeof buf, "fault %s cleared", std::string(to_string(e.fault)).c_str());
      break;
    case EventKind::kEmergency:
      return "emergency on " + joint_name(e.joint, info) + emcy_code_text(e, info);
    case EventKind::kMotionFinished:
      std::snprintf(buf, sizeof buf, "motion finished (command %llu)",
                    static_cast<unsigned long long>(e.command_id));
      break;
    case EventKind::kMotionStopped:
      std::snprintf(buf, sizeof buf, "motion stopped before its target (command %llu)",
                    static_cast<unsigned long long>(e.command_id));
      break;
    case EventKind::kEventsLost:
      std::snprintf(buf, sizeof buf, "%.0f events lost (ring full)", e.value);
      break;
    case EventKind::kLateCycle:
      std::snprintf(buf, sizeof buf, "late cycle: woke %.1f ms after its deadline", e.value * 1e3);
      break;
    case EventKind::kNodeRebooted:
      std::snprintf(buf, sizeof buf, ": node %u booted again, operational after %.3f s",
                    static_cast<unsigned>(e.code), e.value);
      return joint_name(e.joint, info) + buf;
    case EventKind::kParamChanged:
      std::snprintf(buf, sizeof buf, " %.9g -> %.9g (command %llu)", e.previous, e.value,
                    static_cast<unsigned long long>(e.command_id));
      return "parameter " +
             (e.joint >= 0 && e.joint < static_cast<int>(info.param_names.size())
                  ? info.param_names[static_cast<std::size_t>(e.joint)]
                  : std::to_string(e.joint)) +
             buf;
  }
  return buf;
}

}  // namespace jointd::protocol
