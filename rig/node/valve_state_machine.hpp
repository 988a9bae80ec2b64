// The device side of the CiA 408 device state machine: which state a device control word moves
// a valve to, one transition per step (DISABLED → HOLD → ACTIVE and back; clearing M leaves
// ACTIVE, clearing H leaves HOLD, clearing D leaves DISABLED for INIT). In FAULT_HOLD clearing H
// falls to FAULT_DISABLED; a rising edge of R resets a fault state to its non-fault twin once
// its cause is gone. The automatic transitions (NOT_READY → INIT at power-on, into and out of
// FAULT_REACTION) are the node's to make; the types are the drivers' (drivers/cia408).
#pragma once

#include <cstdint>

#include "drivers/cia408/device_state.hpp"

namespace jointd::rig {

cia408::DeviceState valve_transition(cia408::DeviceState state, std::uint16_t control_word,
                                     bool reset_edge, bool fault_cause);

}  // namespace jointd::rig
