// The device side of the CiA 408 state machine: one state per step up and down, the fault twins,
// and a reset that needs both the rising edge of R and the cause gone.
#include "rig/node/valve_state_machine.hpp"

#include <gtest/gtest.h>

namespace jointd::rig {
namespace {

using cia408::DeviceState;
namespace cw = cia408::cw;

TEST(ValveStateMachine, WalksOneStatePerStep) {
  DeviceState s = DeviceState::kInit;
  s = valve_transition(s, cw::kActive, false, false);
  EXPECT_EQ(s, DeviceState::kDisabled);
  s = valve_transition(s, cw::kActive, false, false);
  EXPECT_EQ(s, DeviceState::kHold);
  s = valve_transition(s, cw::kActive, false, false);
  EXPECT_EQ(s, DeviceState::kActive);
  EXPECT_EQ(valve_transition(s, cw::kActive, false, false), DeviceState::kActive);
  // Clearing M leaves ACTIVE, clearing H leaves HOLD, clearing D leaves DISABLED.
  s = valve_transition(s, cw::kDisabled, false, false);
  EXPECT_EQ(s, DeviceState::kHold);
  s = valve_transition(s, cw::kDisabled, false, false);
  EXPECT_EQ(s, DeviceState::kDisabled);
  EXPECT_EQ(valve_transition(s, 0, false, false), DeviceState::kInit);
  EXPECT_EQ(valve_transition(DeviceState::kHold, cw::kHold, false, false), DeviceState::kHold);
  EXPECT_EQ(valve_transition(DeviceState::kNotReady, cw::kActive, false, false),
            DeviceState::kNotReady)
      << "power-up is the node's";
}

TEST(ValveStateMachine, FaultsResetToTheirTwinOnceTheCauseIsGone) {
  const std::uint16_t reset = cw::kActive | cw::kReset;
  EXPECT_EQ(valve_transition(DeviceState::kFaultReaction, reset, true, false),
            DeviceState::kFaultReaction)
      << "the reaction ends on its own";
  EXPECT_EQ(valve_transition(DeviceState::kFaultDisabled, reset, false, false),
            DeviceState::kFaultDisabled)
      << "no edge";
  EXPECT_EQ(valve_transition(DeviceState::kFaultDisabled, reset, true, true),
            DeviceState::kFaultDisabled)
      << "cause persists";
  EXPECT_EQ(valve_transition(DeviceState::kFaultDisabled, reset, true, false),
            DeviceState::kDisabled);
  EXPECT_EQ(valve_transition(DeviceState::kFaultHold, reset, true, false), DeviceState::kHold);
  EXPECT_EQ(valve_transition(DeviceState::kFaultHold, cw::kDisabled, false, true),
            DeviceState::kFaultDisabled)
      << "clearing H leaves (fault) hold";
}

}  // namespace
}  // namespace jointd::rig
