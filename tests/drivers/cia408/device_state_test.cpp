// The CiA 408 device state machine, master side: every status pattern of the spec's table, the
// control word per request, and the fault reset's rising edge of R, only when asked.
#include "drivers/cia408/device_state.hpp"

#include <gtest/gtest.h>

namespace jointd::cia408 {
namespace {

TEST(DeviceState, DecodesEveryStateOfTheTableAndBack) {
  const struct {
    std::uint16_t rmhd;
    DeviceState s;
    const char* name;
  } table[] = {{0b0000, DeviceState::kNotReady, "NOT_READY"},
               {0b1000, DeviceState::kInit, "INIT"},
               {0b1001, DeviceState::kDisabled, "DISABLED"},
               {0b1011, DeviceState::kHold, "HOLD"},
               {0b1111, DeviceState::kActive, "ACTIVE"},
               {0b0001, DeviceState::kFaultDisabled, "FAULT_DISABLED"},
               {0b0011, DeviceState::kFaultHold, "FAULT_HOLD"},
               {0b0111, DeviceState::kFaultReaction, "FAULT_REACTION"}};
  for (const auto& t : table) {
    // The detail bits 9..11 do not change the state.
    EXPECT_EQ(decode_status_word(static_cast<std::uint16_t>(t.rmhd | 0x0E00)), t.s) << t.name;
    EXPECT_EQ(sw::for_state(t.s), t.rmhd) << t.name;
    EXPECT_EQ(to_string(t.s), t.name);
  }
  EXPECT_EQ(decode_status_word(0b0101), DeviceState::kNotReady);  // not a state: not ready
  EXPECT_TRUE(is_fault(DeviceState::kFaultHold));
  EXPECT_FALSE(is_fault(DeviceState::kHold));
}

TEST(DeviceState, SendsTheRequestedStatesBits) {
  DeviceStateMachine m;
  const std::uint16_t disabled = sw::for_state(DeviceState::kDisabled);
  EXPECT_EQ(m.step(disabled), cw::kDisabled);  // the default request
  m.request(ValveRequest::kHold);
  EXPECT_EQ(m.step(disabled), cw::kHold);
  m.request(ValveRequest::kActive);
  EXPECT_EQ(m.step(sw::for_state(DeviceState::kHold)), cw::kActive);
  EXPECT_FALSE(m.active());
  EXPECT_EQ(m.step(sw::for_state(DeviceState::kActive)), cw::kActive);
  EXPECT_TRUE(m.active());
  EXPECT_EQ(m.cycles_in_state(), 0u);
  m.step(sw::for_state(DeviceState::kActive));
  EXPECT_EQ(m.cycles_in_state(), 1u);
  m.request(ValveRequest::kInit);
  EXPECT_EQ(m.step(sw::for_state(DeviceState::kActive)), 0u);
  EXPECT_EQ(m.faults_seen(), 0u);
}

TEST(DeviceState, ResetsAFaultOnlyWhenAskedWithARisingEdgeOfR) {
  DeviceStateMachine m;
  m.request(ValveRequest::kActive);
  const std::uint16_t reaction = sw::for_state(DeviceState::kFaultReaction);
  const std::uint16_t fault = sw::for_state(DeviceState::kFaultDisabled);
  m.step(sw::for_state(DeviceState::kActive));
  EXPECT_EQ(m.step(reaction), cw::kActive);  // no reset unless asked
  EXPECT_EQ(m.step(fault), cw::kActive);
  EXPECT_EQ(m.faults_seen(), 1u) << "reaction then fault is one fault";
  EXPECT_TRUE(m.faulted());
  m.request_fault_reset();
  EXPECT_EQ(m.step(fault) & cw::kReset, 0u) << "R low first";
  EXPECT_EQ(m.step(fault), cw::kActive | cw::kReset) << "then the rising edge";
  EXPECT_EQ(m.step(fault), cw::kActive | cw::kReset) << "held while the device is in fault";
  EXPECT_EQ(m.step(sw::for_state(DeviceState::kDisabled)), cw::kActive) << "R dropped after";
  EXPECT_EQ(m.step(fault), cw::kActive) << "a new fault: no reset without a new request";
  EXPECT_EQ(m.faults_seen(), 2u);
  // A reset the device does not take (cause persists) gives up, so a later request can edge.
  m.request_fault_reset();
  int high = 0;
  for (int k = 0; k < 80; ++k) high += (m.step(fault) & cw::kReset) != 0;
  EXPECT_EQ(high, 49) << "R high for 49 cycles, then given up";
}

}  // namespace
}  // namespace jointd::cia408
