#include "rig/node/valve_state_machine.hpp"

namespace jointd::rig {

using cia408::DeviceState;

DeviceState valve_transition(DeviceState s, std::uint16_t control_word, bool reset_edge,
                             bool fault_cause) {
  const bool d = control_word & cia408::sw::kD;  // the control word's D, H, M share the bits
  const bool h = control_word & cia408::sw::kH;
  const bool m = control_word & cia408::sw::kM;
  switch (s) {
    case DeviceState::kNotReady:
    case DeviceState::kFaultReaction:
      return s;
    case DeviceState::kInit:
      return d ? DeviceState::kDisabled : s;
    case DeviceState::kDisabled:
      if (!d) return DeviceState::kInit;
      return h ? DeviceState::kHold : s;
    case DeviceState::kHold:
      if (!d || !h) return DeviceState::kDisabled;
      return m ? DeviceState::kActive : s;
    case DeviceState::kActive:
      return d && h && m ? s : DeviceState::kHold;
    case DeviceState::kFaultHold:
      if (reset_edge && !fault_cause) return DeviceState::kHold;
      return h ? s : DeviceState::kFaultDisabled;
    case DeviceState::kFaultDisabled:
      return reset_edge && !fault_cause ? DeviceState::kDisabled : s;
  }
  return s;
}

}  // namespace jointd::rig
