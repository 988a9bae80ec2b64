#include "daemon/valve_axis.hpp"

namespace jointd::daemon {

using cia402::PowerState;
using cia408::DeviceState;

PowerState power_state(DeviceState s) {
  switch (s) {
    case DeviceState::kNotReady: return PowerState::kNotReadyToSwitchOn;
    case DeviceState::kInit:
    case DeviceState::kDisabled: return PowerState::kSwitchOnDisabled;
    case DeviceState::kHold: return PowerState::kSwitchedOn;
    case DeviceState::kActive: return PowerState::kOperationEnabled;
    case DeviceState::kFaultReaction: return PowerState::kFaultReactionActive;
    case DeviceState::kFaultDisabled:
    case DeviceState::kFaultHold: return PowerState::kFault;
  }
  return PowerState::kNotReadyToSwitchOn;
}

cia402::DriveFeedback as_drive_feedback(const cia408::ValveFeedback& f) {
  cia402::DriveFeedback d;
  d.state = power_state(f.state);
  d.statusword = f.status_word;
  d.position = f.position;  // the piston (m) or the hydraulic motor (rad): the axis' "motor"
  d.velocity = 0.0;         // estimated from the positions (the binding has no velocity)
  d.torque = f.spool;       // the axis' effort: the spool, per unit, where mapped
  d.following_error = f.control_deviation;
  return d;
}

cia408::ValveRequest valve_request(cia402::DriveRequest r) {
  switch (r) {
    case cia402::DriveRequest::kDisabled: return cia408::ValveRequest::kDisabled;
    case cia402::DriveRequest::kSwitchedOn:
    case cia402::DriveRequest::kQuickStop: return cia408::ValveRequest::kHold;
    case cia402::DriveRequest::kOperationEnabled: return cia408::ValveRequest::kActive;
  }
  return cia408::ValveRequest::kDisabled;
}

cia408::ValveCommand as_valve_command(const cia402::DriveCommand& c) {
  cia408::ValveCommand v;
  v.request = valve_request(c.request);
  v.spool = c.torque;
  v.position = c.position;
  return v;
}

}  // namespace jointd::daemon
