// A rig valve node (CiA 408) on the wire against the drivers' boot sequence, master and
// cia408::Valve: boot writes taken, the device state machine walked to ACTIVE, the spool set
// point moving the cylinder and the transducer reading it, SDO refusals by state, the fail-safe
// spool when the master's heartbeat stops, and each rig fault (lost supply, stuck spool, failed
// transducer) seen on the bus as its EMCY and status.
#include "rig/node/valve_device.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia408/valve.hpp"
#include "rig/node/drive_node.hpp"
#include "rig/sim/fault.hpp"
#include "tests/rig/support/rig_harness.hpp"

namespace jointd::rig {
namespace {

using cia408::DeviceState;
using cia408::ValveRequest;
using test::RigHarness;
namespace ec = cia408::emcy_code;

HydraulicServoParams cylinder() {  // hydraulic2's lift, on its own (no gravity)
  HydraulicServoParams p;
  p.supply_pressure = 14e6;
  p.valve_coefficient = 3.78e-4;
  p.spool_max = 1e-3;
  p.spool_time_constant = 2e-3;
  p.piston_area = 3.1e-3;
  p.stroke = 0.5;
  p.dead_volume = 1e-4;
  p.leakage = 1e-12;
  p.mass = 470;
  p.viscous_friction = 3000;
  p.coulomb_friction = 400;
  return p;
}

struct ValveNodeTest : ::testing::Test {
  explicit ValveNodeTest(double fail_safe = 0.0) : h(test::unique_hub("valve"), 2.5e-4) {
    DriveNodeOptions o;
    o.node = 1;
    o.device_type = 0x00010198;
    o.cia402 = false;
    ValveDeviceOptions vo;
    vo.scaling = scaling;
    vo.fail_safe_spool = fail_safe;
    o.valve = vo;
    auto p = std::make_unique<HydraulicAxis>(cylinder());
    plant = p.get();
    node = &h.rig.add_node(o, std::move(p));
  }
  void boot(cia408::ControlMode mode = cia408::ControlMode::kSpoolClosedLoop) {
    cia408::ValveConfig vc;
    vc.mode = mode;
    vc.scaling = scaling;
    vc.set_point = cia408::default_set_point(mode);
    canopen::NodeConfig n;
    n.id = 1;
    n.name = "lift";
    n.expected_device_type = 0x00010198;
    n.rpdos = {{canopen::PdoDirection::kRx, 1, 0, 1, {{0x6040, 0, 16, false}, vc.set_point}}};
    n.tpdos = {{canopen::PdoDirection::kTx,
                1,
                0,
                1,
                {{0x6041, 0, 16, false}, vc.spool_actual, vc.transducer.entry}}};
    n.extra_writes = cia408::valve_boot_writes(vc);
    n.heartbeat_producer_s = 0.01;
    n.heartbeat_timeout_s = 0.05;
    n.master_timeout_s = 0.05;
    n.timeouts.boot_up_s = 0.2;
    n.timeouts.sdo_s = 0.02;
    cfg.name = "can0";
    cfg.master_heartbeat_s = 0.01;
    cfg.nodes = {n};
    std::string report;
    ASSERT_TRUE(h.boot(cfg, &report)) << report;
    valve = cia408::Valve(vc);
    std::string error;
    ASSERT_TRUE(valve.bind(h.master->slots(0), nullptr, &error)) << error;
  }
  void cycle(ValveRequest r, double spool = 0.0, double position = 0.0) {
    h.master->process_rx(h.now());
    valve.write({r, spool, position}, h.master->feedback(0), h.master->command(0));
    h.master->send_cycle(h.now());
    h.advance(h.cycle_s);
  }
  // The node's own state (as the rig sees it, not the master).
  DeviceState device_state() const {
    const ValveDevice* v = node->valve();
    return v ? v->state() : DeviceState::kNotReady;
  }
  cia408::ValveFeedback feedback() const { return valve.read(h.master->feedback(0)); }
  bool cycle_until(ValveRequest r, DeviceState s, int n, double spool = 0.0) {
    for (int k = 0; k < n; ++k) {
      cycle(r, spool);
      if (feedback().state == s) return true;
    }
    return false;
  }
  std::vector<std::uint16_t> emcy_codes(std::size_t from = 0) const {
    std::vector<std::uint16_t> codes;
    for (const auto& f : h.frames(RigHarness::id_is(0x81), from)) {
      canopen::EmcyMessage m;
      if (canopen::decode_emcy(f, &m) == canopen::DecodeResult::kOk) codes.push_back(m.error_code);
    }
    return codes;
  }
  void add_fault(const std::string& spec) {
    std::string error;
    const auto f = parse_fault(spec, &error);
    ASSERT_TRUE(f) << error;
    h.rig.add_fault(*f);
  }

  cia408::ValveScaling scaling{10000, 100000, 0};
  RigHarness h;
  HydraulicAxis* plant = nullptr;
  DriveNode* node = nullptr;
  canopen::BusConfig cfg;
  cia408::Valve valve;
};

TEST_F(ValveNodeTest, BootsAsAValveAndTheSpoolMovesTheCylinder) {
  boot();
  EXPECT_EQ(RigHarness::le(0x00010198, 4), h.sdo(1, true, 0x1000, 0).data);
  EXPECT_EQ(node->od().get(0x6042, 0), 1) << "device mode: set points via bus";
  EXPECT_EQ(node->od().get(0x6043, 0), 2) << "control mode from the boot writes";
  EXPECT_EQ(device_state(), DeviceState::kInit);
  // The master asks for ACTIVE; the valve walks up one state per step of its own (0.25 ms).
  std::vector<DeviceState> seen;
  for (int k = 0; k < 10 && feedback().state != DeviceState::kActive; ++k) {
    h.master->process_rx(h.now());
    valve.write({ValveRequest::kActive, 0, 0}, h.master->feedback(0), h.master->command(0));
    h.master->send_cycle(h.now());
    for (int s = 0; s < 8; ++s) {
      h.advance(h.cycle_s / 8);
      if (seen.empty() || seen.back() != device_state()) seen.push_back(device_state());
    }
  }
  EXPECT_EQ(seen, (std::vector<DeviceState>{DeviceState::kDisabled, DeviceState::kHold,
                                            DeviceState::kActive}));
  // +30 % spool: the spool follows within its lag, the piston runs out, the transducer reads it.
  for (int k = 0; k < 100; ++k) cycle(ValveRequest::kActive, 0.3);
  const auto f = feedback();
  EXPECT_NEAR(f.spool, 0.3, 1e-3);
  EXPECT_NEAR(plant->state().spool / 1e-3, 0.3, 1e-3);
  EXPECT_GT(plant->state().position, 0.01) << "moving out";
  EXPECT_NEAR(f.position, plant->state().position, 2 * h.cycle_s * 0.2 + 1e-5)
      << "the transducer lags the true piston by at most a cycle or so";
  EXPECT_FALSE(f.control_deviation);
  // Back to HOLD: the hold set point (0) centres the spool and the piston stays (it rings on
  // the oil column, lightly damped, around where it stopped).
  for (int k = 0; k < 50; ++k) cycle(ValveRequest::kHold, 0.3);
  EXPECT_EQ(feedback().state, DeviceState::kHold);
  EXPECT_NEAR(plant->state().spool, 0.0, 1e-6);
  const double held = plant->state().position;
  for (int k = 0; k < 100; ++k) cycle(ValveRequest::kHold, 0.3);
  EXPECT_NEAR(plant->state().position, held, 1e-3);
}

TEST_F(ValveNodeTest, ControlModeChangesOnlyOutsideTheLoop) {
  boot();
  namespace ab = canopen::sdo_abort;
  EXPECT_EQ(h.sdo(1, false, 0x6043, 0, {5}).abort, ab::kValueRange) << "p/Q: not simulated";
  EXPECT_EQ(h.sdo(1, false, 0x6042, 0, {2}).abort, ab::kValueRange);
  EXPECT_EQ(h.sdo(1, false, 0x6043, 0, {1}).state, canopen::SdoState::kDone);
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kActive, 10));
  EXPECT_EQ(h.sdo(1, false, 0x6043, 0, {2}).abort, ab::kDeviceState);
  EXPECT_EQ(h.sdo(1, false, 0x6301, 1, {0, 0}).abort, ab::kReadOnly);
}

TEST_F(ValveNodeTest, AxisPositionModeClosesTheLoopInTheValve) {
  boot(cia408::ControlMode::kAxisPosition);
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kActive, 10));
  for (int k = 0; k < 1500; ++k) cycle(ValveRequest::kActive, 0.0, 0.05);
  EXPECT_NEAR(plant->state().position, 0.05, 5e-4);
}

struct FailSafeTest : ValveNodeTest {
  FailSafeTest() : ValveNodeTest(-0.05) {}
};

TEST_F(FailSafeTest, HeartbeatLossPutsTheSpoolInItsFailSafePosition) {
  boot();
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kActive, 10));
  for (int k = 0; k < 25; ++k) cycle(ValveRequest::kActive, 0.8);
  ASSERT_NEAR(plant->state().spool / 1e-3, 0.8, 1e-3);
  // The master dies: no heartbeat, no SYNC, no RPDO. The valve waits its 0x1016 time (50 ms).
  const std::size_t mark = h.wire.size();
  const std::int64_t died = h.now();
  int steps = 0;
  while (device_state() == DeviceState::kActive && steps++ < 200) h.advance(0.001);
  const double after = static_cast<double>(h.now() - died) * 1e-9;
  EXPECT_GT(after, 0.045);
  EXPECT_LT(after, 0.07);
  EXPECT_EQ(emcy_codes(mark), std::vector<std::uint16_t>{ec::kHeartbeat});
  h.advance(0.02);
  EXPECT_EQ(device_state(), DeviceState::kFaultDisabled);
  EXPECT_NEAR(plant->state().spool / 1e-3, -0.05, 1e-3) << "the configured fail-safe, not centre";
}

TEST_F(ValveNodeTest, SupplyLossIsAFaultUntilThePressureReturns) {
  boot();
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kActive, 10));
  const double t = h.rig.now();
  add_fault("supply_loss:node=1:t=" + std::to_string(t + 0.02) + ":for=0.2");
  const std::size_t mark = h.wire.size();
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kFaultDisabled, 30, 0.2));
  EXPECT_EQ(emcy_codes(mark), std::vector<std::uint16_t>{ec::kSupplyPressure});
  // A reset while the supply is still lost is not taken.
  valve.request_fault_reset();
  for (int k = 0; k < 20; ++k) cycle(ValveRequest::kActive);
  EXPECT_EQ(feedback().state, DeviceState::kFaultDisabled);
  while (h.rig.now() < t + 0.25) cycle(ValveRequest::kActive);
  valve.request_fault_reset();
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kActive, 20));
  const auto codes = emcy_codes(mark);
  EXPECT_EQ(codes.back(), 0x0000) << "error reset";
}

TEST_F(ValveNodeTest, AStuckSpoolShowsAsControlDeviationThenAFault) {
  boot();
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kActive, 10));
  add_fault("valve_stuck:node=1:t=" + std::to_string(h.rig.now()));
  cycle(ValveRequest::kActive, 0.0);
  const std::size_t mark = h.wire.size();
  bool deviation_seen = false;
  for (int k = 0; k < 60 && feedback().state == DeviceState::kActive; ++k) {
    cycle(ValveRequest::kActive, 0.6);
    deviation_seen |= feedback().control_deviation;
  }
  EXPECT_TRUE(deviation_seen) << "status word bit 11 before the fault";
  EXPECT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kFaultDisabled, 5));
  EXPECT_EQ(emcy_codes(mark), std::vector<std::uint16_t>{ec::kSpoolDeviation});
  EXPECT_NEAR(feedback().spool, 0.0, 1e-3) << "stuck where it was";
}

TEST_F(ValveNodeTest, AFailedTransducerFreezesAndFaults) {
  boot();
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kActive, 10));
  for (int k = 0; k < 40; ++k) cycle(ValveRequest::kActive, 0.3);
  add_fault("transducer_failure:node=1:t=" + std::to_string(h.rig.now()));
  const std::size_t mark = h.wire.size();
  ASSERT_TRUE(cycle_until(ValveRequest::kActive, DeviceState::kFaultDisabled, 10, 0.3));
  EXPECT_EQ(emcy_codes(mark), std::vector<std::uint16_t>{ec::kTransducer});
  const double frozen = feedback().position;
  for (int k = 0; k < 20; ++k) cycle(ValveRequest::kActive);
  EXPECT_EQ(feedback().position, frozen);
  EXPECT_NE(plant->state().position, frozen) << "the piston coasted on; the reading did not";
}

}  // namespace
}  // namespace jointd::rig
