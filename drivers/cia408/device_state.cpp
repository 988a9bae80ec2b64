#include "drivers/cia408/device_state.hpp"

namespace jointd::cia408 {

std::string_view to_string(DeviceState s) {
  switch (s) {
    case DeviceState::kNotReady:
      return "NOT_READY";
    case DeviceState::kInit:
      return "INIT";
    case DeviceState::kDisabled:
      return "DISABLED";
    case DeviceState::kHold:
      return "HOLD";
    case DeviceState::kActive:
      return "ACTIVE";
    case DeviceState::kFaultDisabled:
      return "FAULT_DISABLED";
    case DeviceState::kFaultHold:
      return "FAULT_HOLD";
    case DeviceState::kFaultReaction:
      return "FAULT_REACTION";
  }
  return "?";
}

DeviceState decode_status_word(std::uint16_t status_word) {
  switch (status_word & sw::kStateMask) {
    case 0b1000:
      return DeviceState::kInit;
    case 0b1001:
      return DeviceState::kDisabled;
    case 0b1011:
      return DeviceState::kHold;
    case 0b1111:
      return DeviceState::kActive;
    case 0b0001:
      return DeviceState::kFaultDisabled;
    case 0b0011:
      return DeviceState::kFaultHold;
    case 0b0111:
      return DeviceState::kFaultReaction;
    default:
      return DeviceState::kNotReady;
  }
}

bool is_fault(DeviceState s) {
  return s == DeviceState::kFaultDisabled || s == DeviceState::kFaultHold ||
         s == DeviceState::kFaultReaction;
}

std::uint16_t sw::for_state(DeviceState s) {
  switch (s) {
    case DeviceState::kNotReady:
      return 0b0000;
    case DeviceState::kInit:
      return 0b1000;
    case DeviceState::kDisabled:
      return 0b1001;
    case DeviceState::kHold:
      return 0b1011;
    case DeviceState::kActive:
      return 0b1111;
    case DeviceState::kFaultDisabled:
      return 0b0001;
    case DeviceState::kFaultHold:
      return 0b0011;
    case DeviceState::kFaultReaction:
      return 0b0111;
  }
  return 0;
}

std::uint16_t DeviceStateMachine::step(std::uint16_t status_word) {
  const DeviceState s = decode_status_word(status_word);
  if (first_ || s != state_) {
    // One fault, one count: entering the fault family from outside it.
    if (is_fault(s) && (first_ || !is_fault(state_))) ++faults_seen_;
    if (is_fault(state_) && !is_fault(s)) reset_armed_ = false;
    state_ = s;
    cycles_in_state_ = 0;
    first_ = false;
  } else {
    ++cycles_in_state_;
  }
  std::uint16_t bits = 0;
  switch (request_) {
    case ValveRequest::kInit:
      bits = 0;
      break;
    case ValveRequest::kDisabled:
      bits = cw::kDisabled;
      break;
    case ValveRequest::kHold:
      bits = cw::kHold;
      break;
    case ValveRequest::kActive:
      bits = cw::kActive;
      break;
  }
  if (!is_fault(s)) return bits;
  // In a fault the D/H/M bits still say where to go after the reset (FAULT_HOLD → HOLD); R gets
  // a rising edge: one cycle low, then high until the device leaves the fault. If it stays (the
  // cause persists), drop R so a later request can edge again.
  if (s == DeviceState::kFaultReaction || !reset_armed_) return bits;
  if (reset_phase_ == 0) {
    reset_phase_ = 1;
    return bits;
  }
  if (++reset_phase_ > 50) {
    reset_armed_ = false;
    return bits;
  }
  return static_cast<std::uint16_t>(bits | cw::kReset);
}

}  // namespace jointd::cia408
