// A rig drive node on the wire against the drivers' master pieces: boot-up and NMT, SDO
// configuration and its refusals, the power state machine, the heartbeat consumer's reaction,
// and the cyclic modes following their setpoints on a simple plant.
#include "rig/node/drive_node.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia402/objects.hpp"
#include "tests/rig/support/rig_harness.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::rig {
namespace {

namespace ab = canopen::sdo_abort;
using cia402::DriveCommand;
using cia402::DriveRequest;
using cia402::Mode;
using cia402::PowerState;
using test::RigHarness;

struct NodeTest : ::testing::Test {
  NodeTest() : h(test::unique_hub("node")) {}
  test::Inertia& add(std::uint8_t id = 1) {
    auto p = std::make_unique<test::Inertia>();
    auto* raw = p.get();
    DriveNodeOptions o;
    o.node = id;
    h.rig.add_node(o, std::move(p));
    return *raw;
  }
  void boot(Mode mode, int nodes = 1, cia402::DriveConfig dc = {}) {
    if (!dc.quick_stop_option) dc.quick_stop_option = 2;
    if (!dc.fault_reaction_option) dc.fault_reaction_option = 2;
    cfg = test::rig_bus_config(nodes, mode, dc);
    std::string report;
    ASSERT_TRUE(h.boot(cfg, &report)) << report;
    for (int i = 0; i < nodes; ++i) {
      cia402::DriveConfig d = dc;
      d.mode = mode;
      h.drives.emplace_back(d);
    }
  }
  static std::function<DriveCommand(std::size_t)> request(DriveRequest r, double target = 0) {
    return [=](std::size_t) {
      DriveCommand c;
      c.request = r;
      c.position = c.velocity = c.torque = target;
      return c;
    };
  }
  RigHarness h;
  canopen::BusConfig cfg;
};

TEST_F(NodeTest, BootUpMessageThenNmtStates) {
  add(3);
  h.advance(0.001);
  auto boot = h.frames(RigHarness::id_is(0x703));
  ASSERT_EQ(boot.size(), 1u);
  EXPECT_EQ(boot[0].len, 1);
  EXPECT_EQ(boot[0].data[0], 0x00);
  EXPECT_EQ(h.rig.node(0).nmt(), canopen::NmtState::kPreOperational);
  // Heartbeat producer set by SDO: 0x7F every 10 ms.
  EXPECT_EQ(h.sdo(3, false, 0x1017, 0, RigHarness::le(10, 2)).state, canopen::SdoState::kDone);
  std::size_t mark = h.wire.size();
  h.advance(0.1);
  auto hbs = h.frames(RigHarness::id_is(0x703), mark);
  ASSERT_GE(hbs.size(), 9u);
  ASSERT_LE(hbs.size(), 11u);
  EXPECT_EQ(hbs.back().data[0], 0x7F);
  // Start → operational (0x05), stop → 0x04 and SDO goes unanswered.
  h.master_bus.send(canopen::make_nmt_command(canopen::NmtCommand::kStart, 3));
  h.advance(0.05);
  EXPECT_EQ(h.rig.node(0).nmt(), canopen::NmtState::kOperational);
  EXPECT_EQ(h.frames(RigHarness::id_is(0x703)).back().data[0], 0x05);
  h.master_bus.send(canopen::make_nmt_command(canopen::NmtCommand::kStop, 0));  // all nodes
  h.advance(0.05);
  EXPECT_EQ(h.frames(RigHarness::id_is(0x703)).back().data[0], 0x04);
  EXPECT_EQ(h.sdo(3, true, 0x1000, 0).state, canopen::SdoState::kFailed);
  // An NMT command for another node changes nothing.
  h.master_bus.send(canopen::make_nmt_command(canopen::NmtCommand::kEnterPreOperational, 4));
  h.advance(0.01);
  EXPECT_EQ(h.rig.node(0).nmt(), canopen::NmtState::kStopped);
  h.master_bus.send(canopen::make_nmt_command(canopen::NmtCommand::kEnterPreOperational, 3));
  h.advance(0.01);
  EXPECT_EQ(h.rig.node(0).nmt(), canopen::NmtState::kPreOperational);
  // Reset communication: boot-up again, communication objects back to defaults, 0x6060 kept.
  EXPECT_EQ(h.sdo(3, false, 0x6060, 0, {9}).state, canopen::SdoState::kDone);
  mark = h.wire.size();
  h.master_bus.send(canopen::make_nmt_command(canopen::NmtCommand::kResetCommunication, 3));
  h.advance(0.005);
  auto again = h.frames(RigHarness::id_is(0x703), mark);
  ASSERT_FALSE(again.empty());
  EXPECT_EQ(again[0].data[0], 0x00);
  EXPECT_EQ(h.rig.node(0).od().get(0x1017), 0);
  EXPECT_EQ(h.rig.node(0).od().get(0x6060), 9);
  // Reset node: application objects too.
  h.master_bus.send(canopen::make_nmt_command(canopen::NmtCommand::kResetNode, 3));
  h.advance(0.005);
  EXPECT_EQ(h.rig.node(0).od().get(0x6060), 0);
}

// The drive's process data is the profile's table (drivers/cia402/objects.hpp), type and
// access as the table says, every row PDO-mappable.
TEST_F(NodeTest, ProcessDataObjectsAreTheProfileTables) {
  add();
  const ObjectDictionary& od = h.rig.node(0).od();
  for (const cia402::ProfileObject& o : cia402::kObjects) {
    const ObjectEntry* e = od.find(o.index, o.sub);
    ASSERT_NE(e, nullptr) << o.name;
    EXPECT_EQ(e->type, integer_type(o.bits, o.is_signed)) << o.name;
    EXPECT_EQ(e->access, o.master_writes ? Access::kRw : Access::kRo) << o.name;
    EXPECT_EQ(e->mappable, o.pdo) << o.name;
  }
}

TEST_F(NodeTest, IdentityObjectsReadBySdo) {
  add(2);
  h.advance(0.001);
  auto dt = h.sdo(2, true, 0x1000, 0);
  ASSERT_EQ(dt.state, canopen::SdoState::kDone);
  ASSERT_EQ(dt.data.size(), 4u);
  EXPECT_EQ(dt.data[0] | (dt.data[1] << 8), 0x0192);
  auto name = h.sdo(2, true, 0x1008, 0);  // segmented upload through the drivers' client
  ASSERT_EQ(name.state, canopen::SdoState::kDone);
  EXPECT_EQ(std::string(name.data.begin(), name.data.end()), "jointsim servo");
  auto vendor = h.sdo(2, true, 0x1018, 1);
  ASSERT_EQ(vendor.state, canopen::SdoState::kDone);
  EXPECT_EQ(vendor.data[0] | (vendor.data[1] << 8), 0x04D2);
  auto modes = h.sdo(2, true, 0x6502, 0);
  EXPECT_EQ(modes.data[1] & 0x03, 0x03);  // CSP (bit 7) ... CSV/CST bits 8, 9
}

TEST_F(NodeTest, RefusesInvalidWritesWithTheRightAbortCodes) {
  add(1);
  h.advance(0.001);
  auto abort_of = [&](std::uint16_t i, std::uint8_t s, std::vector<std::uint8_t> d) {
    auto r = h.sdo(1, false, i, s, std::move(d));
    EXPECT_EQ(r.state, canopen::SdoState::kAborted) << std::hex << i << ":" << int(s);
    return r.abort;
  };
  using V = std::vector<std::uint8_t>;
  EXPECT_EQ(h.sdo(1, true, 0x2345, 0).abort, ab::kNoObject);
  EXPECT_EQ(h.sdo(1, true, 0x1018, 9).abort, ab::kNoSubIndex);
  EXPECT_EQ(abort_of(0x1000, 0, RigHarness::le(0x192, 4)), ab::kReadOnly);
  EXPECT_EQ(abort_of(0x6041, 0, RigHarness::le(0, 2)), ab::kReadOnly);
  EXPECT_EQ(abort_of(0x6064, 0, RigHarness::le(0, 4)), ab::kReadOnly);
  EXPECT_EQ(abort_of(0x607A, 0, RigHarness::le(0, 2)), ab::kLengthTooLow);
  EXPECT_EQ(abort_of(0x605A, 0, RigHarness::le(9, 2)), ab::kValueRange);
  EXPECT_EQ(abort_of(0x605E, 0, RigHarness::le(5, 2)), ab::kValueRange);
  EXPECT_EQ(abort_of(0x6060, 0, V{1}), ab::kValueRange);  // profile position: not supported
  EXPECT_EQ(abort_of(0x1016, 1, RigHarness::le(0x00800064, 4)), ab::kValueRange);  // node 128
  // PDO mapping rules.
  EXPECT_EQ(h.sdo(1, false, 0x1400, 1, RigHarness::le(0x201, 4)).state, canopen::SdoState::kDone);
  EXPECT_EQ(abort_of(0x1600, 0, V{0}), ab::kDeviceState);  // PDO valid: disable it first
  EXPECT_EQ(h.sdo(1, false, 0x1400, 1, RigHarness::le(0x80000201, 4)).state,
            canopen::SdoState::kDone);
  EXPECT_EQ(h.sdo(1, false, 0x1600, 0, V{0}).state, canopen::SdoState::kDone);
  EXPECT_EQ(abort_of(0x1600, 1, RigHarness::le(0x23450010, 4)), ab::kNoObject);
  EXPECT_EQ(abort_of(0x1600, 1, RigHarness::le(0x10000020, 4)), ab::kNotMappable);     // 0x1000
  EXPECT_EQ(abort_of(0x1600, 1, RigHarness::le(0x60410010, 4)), ab::kNotMappable);     // ro in RPDO
  EXPECT_EQ(abort_of(0x1600, 1, RigHarness::le(0x607A0010, 4)), ab::kLengthMismatch);  // 16 of 32
  for (std::uint8_t s = 1; s <= 3; ++s)
    EXPECT_EQ(h.sdo(1, false, 0x1600, s, RigHarness::le(0x607A0020, 4)).state,
              canopen::SdoState::kDone);
  EXPECT_EQ(abort_of(0x1600, 0, V{3}), ab::kPdoLengthExceeded);  // 96 bits
  EXPECT_EQ(abort_of(0x1600, 0, V{9}), ab::kValueRange);
  EXPECT_EQ(h.sdo(1, false, 0x1600, 0, V{2}).state, canopen::SdoState::kDone);
  EXPECT_EQ(abort_of(0x1600, 1, RigHarness::le(0x60400010, 4)), ab::kDeviceState);  // count != 0
  EXPECT_EQ(abort_of(0x1800, 2, V{245}), ab::kValueRange);  // reserved transmission type
  // Nothing refused was stored.
  EXPECT_EQ(h.rig.node(0).od().get(0x605A), 2);
  EXPECT_EQ(h.rig.node(0).od().get(0x1600, 0), 2);
}

TEST_F(NodeTest, PowerStateMachineThroughTheMaster) {
  add(1);
  boot(Mode::kCyclicVelocity);
  EXPECT_EQ(h.rig.node(0).power(), PowerState::kSwitchOnDisabled);
  EXPECT_TRUE(h.cycle_until(PowerState::kReadyToSwitchOn, 10, request(DriveRequest::kDisabled)) ||
              h.rig.node(0).power() == PowerState::kSwitchOnDisabled);
  ASSERT_TRUE(h.cycle_until(PowerState::kSwitchedOn, 20, request(DriveRequest::kSwitchedOn)));
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 20,
                            request(DriveRequest::kOperationEnabled, 20)));
  for (int k = 0; k < 100; ++k) h.cycle(request(DriveRequest::kOperationEnabled, 20.0));
  EXPECT_NEAR(h.rig.node(0).measured().velocity, 20.0, 0.5);
  // Quick stop (0x605A = 2): quick stop active, ramps down, then switch on disabled.
  h.cycle(request(DriveRequest::kQuickStop));
  h.cycle(request(DriveRequest::kQuickStop));
  EXPECT_EQ(h.rig.node(0).power(), PowerState::kQuickStopActive);
  ASSERT_TRUE(h.cycle_until(PowerState::kSwitchOnDisabled, 500, request(DriveRequest::kQuickStop)));
  EXPECT_LT(std::abs(h.rig.node(0).measured().velocity), 0.05);
  // Disable from operation enabled.
  ASSERT_TRUE(
      h.cycle_until(PowerState::kOperationEnabled, 20, request(DriveRequest::kOperationEnabled)));
  ASSERT_TRUE(h.cycle_until(PowerState::kSwitchOnDisabled, 20, request(DriveRequest::kDisabled)));
  // A drive fault: fault reaction, fault, EMCY; reset only after the cause is gone.
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 20,
                            request(DriveRequest::kOperationEnabled, 10)));
  const std::size_t mark = h.wire.size();
  h.rig.node(0).inject_fault(0x2310, h.now(), h.rig_bus);
  EXPECT_EQ(h.rig.node(0).power(), PowerState::kFaultReactionActive);
  ASSERT_TRUE(h.cycle_until(PowerState::kFault, 500, request(DriveRequest::kOperationEnabled, 10)));
  auto emcy = h.frames(RigHarness::id_is(0x81), mark);
  ASSERT_FALSE(emcy.empty());
  EXPECT_EQ(emcy[0].data[0], 0x10);
  EXPECT_EQ(emcy[0].data[1], 0x23);
  EXPECT_EQ(emcy[0].data[2], 0x03);  // error register: generic + current
  EXPECT_EQ(h.master->status(0).last_emcy.error_code, 0x2310);
  for (int k = 0; k < 20; ++k) {
    h.drives[0].request_fault_reset();
    h.cycle(request(DriveRequest::kDisabled));
  }
  EXPECT_EQ(h.rig.node(0).power(), PowerState::kFault);  // cause still present
  h.rig.node(0).clear_fault_cause();
  h.drives[0].request_fault_reset();
  ASSERT_TRUE(h.cycle_until(PowerState::kSwitchOnDisabled, 20, request(DriveRequest::kDisabled)));
  auto after = h.frames(RigHarness::id_is(0x81), mark);
  EXPECT_EQ(after.back().data[0], 0x00);  // error reset EMCY
  EXPECT_EQ(after.back().data[1], 0x00);
  EXPECT_EQ(h.rig.node(0).od().get(0x1003, 0), 1);  // the history keeps the fault
  EXPECT_EQ(h.rig.node(0).od().get(0x1003, 1), 0x2310);
}

TEST_F(NodeTest, MasterSilenceStopsTheMotorByTheFaultReactionAndSendsEmcy8130) {
  add(1);
  boot(Mode::kCyclicVelocity);
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30,
                            request(DriveRequest::kOperationEnabled, 30)));
  for (int k = 0; k < 100; ++k) h.cycle(request(DriveRequest::kOperationEnabled, 30.0));
  ASSERT_NEAR(h.rig.node(0).measured().velocity, 30.0, 1.0);
  const std::size_t mark = h.wire.size();
  const std::int64_t silent_from = h.now();
  // The master dies: nothing more from it.
  double min_v = 1e9;
  for (int k = 0; k < 200; ++k) {
    h.advance(0.002);
    min_v = std::min(min_v, std::abs(h.rig.node(0).measured().velocity));
  }
  auto emcy = h.frames(RigHarness::id_is(0x81), mark);
  ASSERT_FALSE(emcy.empty());
  EXPECT_EQ(emcy[0].data[0] | (emcy[0].data[1] << 8), 0x8130);
  EXPECT_EQ(emcy[0].data[2] & 0x10, 0x10);  // communication bit
  // Last master heartbeat was at most 10 ms before silence; timeout 50 ms.
  const double after = static_cast<double>(emcy[0].timestamp_ns - silent_from) * 1e-9;
  EXPECT_GT(after, 0.035);
  EXPECT_LT(after, 0.065);
  EXPECT_EQ(h.rig.node(0).power(), PowerState::kFault);
  EXPECT_TRUE(h.rig.node(0).master_lost());
  EXPECT_LT(std::abs(h.rig.node(0).measured().velocity), 0.05);  // stopped by the ramp (0x605E = 2)
}

TEST_F(NodeTest, CspFollowsASine) {
  add(1);
  boot(Mode::kCyclicPosition);
  auto sine = [&](std::size_t) {
    DriveCommand c;
    c.request = DriveRequest::kOperationEnabled;
    c.position = 1.0 * std::sin(2 * M_PI * 1.0 * h.rig.now());
    return c;
  };
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30, sine));
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    h.cycle(sine);
    // The drive gets the target one cycle late (RPDO latched at SYNC): compare with that.
    const double expected = std::sin(2 * M_PI * (h.rig.now() - 2 * h.cycle_s));
    if (k > 250) worst = std::max(worst, std::abs(h.rig.node(0).measured().position - expected));
  }
  EXPECT_LT(worst, 0.03) << "rad";
  // The master reads the position back through TPDO1; it was sampled at the last SYNC, one cycle
  // of motion (|v| ≤ 2π rad/s × 2 ms) ago.
  h.master->process_rx(h.now());
  const auto fb = h.drives[0].read(h.master->feedback(0));
  EXPECT_NEAR(fb.position, h.rig.node(0).measured().position, 2 * M_PI * h.cycle_s + 0.002);
  EXPECT_EQ(fb.mode_display, Mode::kCyclicPosition);
}

TEST_F(NodeTest, CsvFollowsAVelocity) {
  add(1);
  boot(Mode::kCyclicVelocity);
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30,
                            request(DriveRequest::kOperationEnabled, -15)));
  for (int k = 0; k < 200; ++k) h.cycle(request(DriveRequest::kOperationEnabled, -15.0));
  EXPECT_NEAR(h.rig.node(0).measured().velocity, -15.0, 0.15);  // 1 %
  h.master->process_rx(h.now());
  EXPECT_NEAR(h.drives[0].read(h.master->feedback(0)).velocity, -15.0, 0.2);
}

TEST_F(NodeTest, CstAppliesTheTorque) {
  add(1);
  boot(Mode::kCyclicTorque);
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30,
                            request(DriveRequest::kOperationEnabled, 0.01)));
  const double v0 = h.rig.node(0).measured().velocity;
  for (int k = 0; k < 50; ++k) h.cycle(request(DriveRequest::kOperationEnabled, 0.01));
  // J = 1e-4, b = 1e-4: ω(t) = ω0 e^{−t b/J} + τ/b (1 − e^{−t b/J}); the torque arrives with the
  // RPDO one or two cycles late (tolerance: two cycles of τ/J).
  const double t = 50 * h.cycle_s;
  const double expected = (0.01 / 1e-4 - v0) * (1 - std::exp(-t));
  const double dv = h.rig.node(0).measured().velocity - v0;
  EXPECT_NEAR(dv, expected, 0.01 / 1e-4 * 2 * h.cycle_s);
  EXPECT_GT(dv, 0.9 * expected);
  h.master->process_rx(h.now());
  EXPECT_NEAR(h.drives[0].read(h.master->feedback(0)).torque, 0.01, 0.0011);
}

TEST_F(NodeTest, DcMotorPlantFollowsCsv) {
  DcMotorParams m;
  m.resistance = 1.0;
  m.inductance = 1e-3;
  m.torque_constant = 0.1;
  m.back_emf_constant = 0.1;
  m.rotor_inertia = 1e-4;
  m.current_limit = 20;
  m.voltage_limit = 48;
  DriveNodeOptions o;
  o.node = 1;
  h.rig.add_node(o, std::make_unique<DcMotorAxis>(m, CurrentLoopParams{5.0, 5000.0}));
  boot(Mode::kCyclicVelocity);
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30,
                            request(DriveRequest::kOperationEnabled, 50)));
  for (int k = 0; k < 300; ++k) h.cycle(request(DriveRequest::kOperationEnabled, 50.0));
  EXPECT_NEAR(h.rig.node(0).measured().velocity, 50.0, 1.0);
}

TEST_F(NodeTest, DcMotorPlantFollowsCsp) {
  DcMotorParams m;
  m.resistance = 1.0;
  m.inductance = 1e-3;
  m.torque_constant = 0.1;
  m.back_emf_constant = 0.1;
  m.rotor_inertia = 1e-4;
  m.current_limit = 30;
  m.voltage_limit = 48;
  DriveNodeOptions o;
  o.node = 1;
  h.rig.add_node(o, std::make_unique<DcMotorAxis>(m, CurrentLoopParams{1.0, 1000.0}));
  boot(Mode::kCyclicPosition);
  auto sine = [&](std::size_t) {
    DriveCommand c;
    c.request = DriveRequest::kOperationEnabled;
    c.position = 0.5 * std::sin(M_PI * h.rig.now());
    return c;
  };
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30, sine));
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    h.cycle(sine);
    const double expected = 0.5 * std::sin(M_PI * (h.rig.now() - 2 * h.cycle_s));
    if (k > 250) worst = std::max(worst, std::abs(h.rig.node(0).measured().position - expected));
  }
  EXPECT_LT(worst, 0.01) << "rad";
}

// ---- Software position limits (0x607D) ----

TEST_F(NodeTest, SoftwareLimitsDefaultOffAndRefuseMinAboveMax) {
  add(1);
  h.advance(0.001);
  EXPECT_EQ(h.rig.node(0).od().get(cia402::obj::kSoftwarePositionLimit, 1), INT32_MIN);
  EXPECT_EQ(h.rig.node(0).od().get(cia402::obj::kSoftwarePositionLimit, 2), INT32_MAX);
  ASSERT_EQ(h.sdo(1, false, 0x607D, 2, RigHarness::le(100, 4)).state, canopen::SdoState::kDone);
  EXPECT_EQ(h.sdo(1, false, 0x607D, 1, RigHarness::le(101, 4)).abort, ab::kValueRange);
  ASSERT_EQ(h.sdo(1, false, 0x607D, 1, RigHarness::le(static_cast<std::uint32_t>(-100), 4)).state,
            canopen::SdoState::kDone);
  EXPECT_EQ(h.sdo(1, false, 0x607D, 2, RigHarness::le(static_cast<std::uint32_t>(-101), 4)).abort,
            ab::kValueRange);
  EXPECT_EQ(h.rig.node(0).od().get(0x607D, 1), -100);
  EXPECT_EQ(h.rig.node(0).od().get(0x607D, 2), 100);
}

TEST_F(NodeTest, CspTargetsAreClampedIntoTheSoftwareLimits) {
  test::Inertia& plant = add(1);
  boot(Mode::kCyclicPosition);
  // ±2048 counts = ±π rad at 4096 counts per revolution.
  ASSERT_EQ(h.sdo(1, false, 0x607D, 1, RigHarness::le(static_cast<std::uint32_t>(-2048), 4)).state,
            canopen::SdoState::kDone);
  ASSERT_EQ(h.sdo(1, false, 0x607D, 2, RigHarness::le(2048, 4)).state, canopen::SdoState::kDone);
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30,
                            request(DriveRequest::kOperationEnabled, 0.0)));
  const double count = 2 * M_PI / 4096;
  auto ramp_to = [&](double goal) {
    const double start = plant.position_;
    for (int k = 0; k <= 500; ++k)
      h.cycle(request(DriveRequest::kOperationEnabled, start + (goal - start) * k / 500.0));
    for (int k = 0; k < 250; ++k) h.cycle(request(DriveRequest::kOperationEnabled, goal));
  };
  ramp_to(5.0);
  EXPECT_NEAR(plant.position_, M_PI, 3 * count);
  EXPECT_TRUE(h.rig.node(0).statusword() & cia402::sw::kInternalLimit);
  ramp_to(-5.0);
  EXPECT_NEAR(plant.position_, -M_PI, 3 * count);
  ramp_to(1.0);  // inside: followed, no limit
  EXPECT_NEAR(plant.position_, 1.0, 3 * count);
  EXPECT_FALSE(h.rig.node(0).statusword() & cia402::sw::kInternalLimit);
}

struct LimitStopTest : NodeTest, ::testing::WithParamInterface<Mode> {};

// At a limit a command further out is not followed: velocity to zero, as a servo does; a command
// back inside is.
TEST_P(LimitStopTest, CsvAndCstStopAtASoftwareLimitAndLeaveItInward) {
  const Mode mode = GetParam();
  test::Inertia& plant = add(1);
  boot(mode);
  ASSERT_EQ(h.sdo(1, false, 0x607D, 2, RigHarness::le(4096, 4)).state, canopen::SdoState::kDone);
  const double out = mode == Mode::kCyclicVelocity ? 20.0 : 0.002;  // rad/s or N·m
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30,
                            request(DriveRequest::kOperationEnabled, out)));
  for (int k = 0; k < 1000; ++k) h.cycle(request(DriveRequest::kOperationEnabled, out));
  // Stopped just past one revolution (the overshoot of a stop by the velocity loop), held there.
  EXPECT_GE(plant.position_, 2 * M_PI);
  EXPECT_LT(plant.position_, 2 * M_PI + 0.2);
  EXPECT_LT(std::abs(plant.velocity_), 0.05);
  EXPECT_TRUE(h.rig.node(0).statusword() & cia402::sw::kInternalLimit);
  for (int k = 0; k < 200; ++k) h.cycle(request(DriveRequest::kOperationEnabled, -out));
  EXPECT_LT(plant.velocity_, -0.5);
  EXPECT_LT(plant.position_, 2 * M_PI);
  EXPECT_FALSE(h.rig.node(0).statusword() & cia402::sw::kInternalLimit);
}
INSTANTIATE_TEST_SUITE_P(Modes, LimitStopTest,
                         ::testing::Values(Mode::kCyclicVelocity, Mode::kCyclicTorque),
                         [](const auto& p) {
                           return p.param == Mode::kCyclicVelocity ? std::string("csv")
                                                                   : std::string("cst");
                         });

// ---- Quick stop: 0x6085 in velocity units per second, distance v²/(2a) ----

TEST_F(NodeTest, QuickStopRampEndsAfterVSquaredOverTwoA) {
  test::Inertia& plant = add(1);
  const double a = 400.0;  // rad/s²: the master writes it in velocity units per second
  cia402::DriveConfig dc;
  dc.quick_stop_deceleration = a;
  boot(Mode::kCyclicVelocity, 1, dc);
  EXPECT_EQ(h.rig.node(0).od().get(0x6085), cia402::velocity_to_units(h.rig.node(0).scaling(), a));
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30,
                            request(DriveRequest::kOperationEnabled, 40)));
  for (int k = 0; k < 200; ++k) h.cycle(request(DriveRequest::kOperationEnabled, 40.0));
  // Cycle by hand to see the node step by step: where the ramp begins and where it ends.
  double before = plant.position_, start = 0, v0 = 0;
  bool stopping = false, stopped = false;
  for (int k = 0; k < 200 && !stopped; ++k) {
    h.master->process_rx(h.now());
    h.drives[0].write(request(DriveRequest::kQuickStop)(0), h.master->feedback(0),
                      h.master->command(0));
    h.master->send_cycle(h.now());
    for (int s = 0; s < 4 && !stopped; ++s) {
      const double v_before = plant.velocity_;
      h.advance(0.0005);
      const bool in_stop = h.rig.node(0).power() == PowerState::kQuickStopActive;
      if (in_stop && !stopping) {
        stopping = true;
        start = before;
        v0 = v_before;
      }
      stopped = stopping && !in_stop;
      before = plant.position_;
    }
  }
  ASSERT_TRUE(stopped);
  EXPECT_EQ(h.rig.node(0).power(), PowerState::kSwitchOnDisabled);
  const double expected = v0 * v0 / (2 * a);  // 2 rad
  EXPECT_NEAR(v0, 40.0, 0.5);
  EXPECT_NEAR(plant.position_ - start, expected, 0.02 * expected) << "v0 " << v0;
}

// ---- Homing (mode 6) on an incremental encoder ----

struct HomingTest : NodeTest {
  // One node on an inertia standing at `start` rad, incremental encoder with its index pulse at
  // motor angle 0 (the shaft's true zero).
  test::Inertia& add_incremental(double start, std::uint64_t seed = 5) {
    auto p = std::make_unique<test::Inertia>();
    p->position_ = start;
    auto* raw = p.get();
    DriveNodeOptions o;
    o.node = 1;
    o.encoder.incremental = true;
    o.encoder.seed = seed;
    h.rig.add_node(o, std::move(p));
    return *raw;
  }
  static std::int64_t true_counts(const test::Inertia& p) {
    return static_cast<std::int64_t>(std::floor(p.position_ * 4096 / (2 * M_PI)));
  }
  void write(std::uint16_t index, std::uint8_t sub, std::int64_t v, int bytes) {
    ASSERT_EQ(
        h.sdo(1, false, index, sub, RigHarness::le(static_cast<std::uint32_t>(v), bytes)).state,
        canopen::SdoState::kDone)
        << std::hex << index;
  }
  void configure(std::int8_t method, double zero_speed, std::int32_t home_offset) {
    const auto& sc = h.rig.node(0).scaling();
    write(cia402::obj::kHomingMethod, 0, method, 1);
    write(cia402::obj::kHomingSpeeds, cia402::obj::kHomingSpeedZero,
          cia402::velocity_to_units(sc, zero_speed), 4);
    write(cia402::obj::kHomingAcceleration, 0, cia402::velocity_to_units(sc, 50.0), 4);
    write(cia402::obj::kHomeOffset, 0, home_offset, 4);
  }
  static std::function<DriveCommand(std::size_t)> homing(bool start) {
    return [=](std::size_t) {
      DriveCommand c;
      c.request = DriveRequest::kOperationEnabled;
      c.mode = Mode::kHoming;
      c.start_homing = start;
      return c;
    };
  }
  // Enables in homing mode, then holds bit 4 until the drive reports it finished (bit 10 with
  // 12 or 13) as the master reads it; the plant's velocity each cycle into *v.
  cia402::DriveFeedback run_homing(int max_cycles, std::vector<double>* v) {
    EXPECT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30, homing(false)));
    cia402::DriveFeedback fb;
    for (int k = 0; k < max_cycles; ++k) {
      h.cycle(homing(true));
      v->push_back(h.rig.node(0).measured().velocity);
      h.master->process_rx(h.now());
      fb = h.drives[0].read(h.master->feedback(0));
      if (fb.target_reached && (fb.homing_attained || fb.homing_error)) break;
    }
    return fb;
  }
  void homes_on_the_index(std::int8_t method, double start) {
    test::Inertia& plant = add_incremental(start);
    cia402::DriveConfig dc;  // configured by the master's boot writes
    dc.homing = cia402::HomingConfig{method, 4.0, 2.0, 50.0, 100};
    boot(Mode::kHoming, 1, dc);
    ASSERT_FALSE(h.rig.node(0).referenced());
    std::vector<double> v;
    const auto fb = run_homing(3000, &v);
    EXPECT_TRUE(fb.homing_attained);
    EXPECT_FALSE(fb.homing_error);
    EXPECT_TRUE(fb.target_reached);
    EXPECT_EQ(fb.mode_display, Mode::kHoming);
    EXPECT_TRUE(h.rig.node(0).referenced());
    // Moved the method's way only, at the zero-search speed.
    const double dir = method == cia402::homing_method::kIndexPositive ? 1.0 : -1.0;
    for (double vk : v) EXPECT_GT(dir * vk, -0.05);
    EXPECT_NEAR(*std::max_element(v.begin(), v.end(),
                                  [&](double x, double y) { return dir * x < dir * y; }) *
                    dir,
                2.0, 0.1);
    // Homed on the index at the true zero: reads the true position + home offset, to a count.
    for (int k = 0; k < 20; ++k) h.cycle(homing(true));
    h.master->process_rx(h.now());
    EXPECT_NEAR(static_cast<double>(h.master->feedback(0)[canopen::slot::kPositionActual]),
                static_cast<double>(true_counts(plant) + 100), 1.0);
    EXPECT_NEAR(static_cast<double>(h.rig.node(0).od().get(0x6064)),
                static_cast<double>(true_counts(plant) + 100), 1.0);
    // ... and keeps doing so in CSP.
    for (int k = 0; k < 100; ++k)
      h.cycle([&](std::size_t) {
        DriveCommand c;
        c.request = DriveRequest::kOperationEnabled;
        c.mode = Mode::kCyclicPosition;
        c.position = cia402::counts_to_position(h.drives[0].config().scaling, 100) + 0.5;
        return c;
      });
    EXPECT_NEAR(plant.position_, 0.5, 0.01);
  }
  void homes_where_it_stands(std::int8_t method) {
    test::Inertia& plant = add_incremental(0.7);
    boot(Mode::kHoming);
    configure(method, 2.0, -250);
    std::vector<double> v;
    const auto fb = run_homing(100, &v);
    EXPECT_TRUE(fb.homing_attained);
    EXPECT_FALSE(fb.homing_error);
    EXPECT_TRUE(h.rig.node(0).referenced());
    EXPECT_NEAR(plant.position_, 0.7, 0.01) << "did not move";
    EXPECT_NEAR(static_cast<double>(h.rig.node(0).od().get(0x6064)), -250.0, 3.0);
  }
};

TEST_F(HomingTest, IncrementalEncoderReadsAnUnknownSeededOffsetUntilHomed) {
  test::Inertia& plant = add_incremental(0.0);
  h.advance(0.001);
  EXPECT_FALSE(h.rig.node(0).referenced());
  const std::int64_t offset = h.rig.node(0).od().get(0x6064) - true_counts(plant);
  EXPECT_NE(offset, 0);
  RigHarness again(test::unique_hub("again"));
  DriveNodeOptions o;
  o.encoder.incremental = true;
  o.encoder.seed = 5;
  again.rig.add_node(o, std::make_unique<test::Inertia>());
  again.advance(0.001);
  EXPECT_EQ(again.rig.node(0).od().get(0x6064), offset) << "same seed, same offset";
  EXPECT_EQ(h.rig.node(0).od().get(0x6502) & (1u << 5), 1u << 5) << "homing supported";
}

TEST_F(HomingTest, Method34FindsTheIndexInThePositiveDirection) {
  homes_on_the_index(cia402::homing_method::kIndexPositive, -1.0);
}

TEST_F(HomingTest, Method33FindsTheIndexInTheNegativeDirection) {
  homes_on_the_index(cia402::homing_method::kIndexNegative, 1.0);
}

TEST_F(HomingTest, Method37MakesTheCurrentPositionHome) {
  homes_where_it_stands(cia402::homing_method::kCurrentPosition);
}

TEST_F(HomingTest, Method35IsTheOlderNumberOf37) {
  homes_where_it_stands(cia402::homing_method::kCurrentPositionOld);
}

TEST_F(HomingTest, WithoutAnIndexPulseHomingFailsAfterTwoRevolutions) {
  test::Inertia& plant = add_incremental(0.0);
  h.rig.node(0).set_index_pulse_lost(true);  // encoder fault
  boot(Mode::kHoming);
  configure(cia402::homing_method::kIndexPositive, 5.0, 0);
  const std::int64_t before = h.rig.node(0).od().get(0x6064);
  std::vector<double> v;
  const auto fb = run_homing(3000, &v);
  EXPECT_TRUE(fb.homing_error);
  EXPECT_FALSE(fb.homing_attained);
  EXPECT_TRUE(fb.target_reached) << "stopped";
  EXPECT_FALSE(h.rig.node(0).referenced());
  EXPECT_GT(plant.position_, 2 * 2 * M_PI) << "searched two revolutions forward";
  EXPECT_LT(plant.position_, 2 * 2 * M_PI + 1.0);
  for (int k = 0; k < 50; ++k) h.cycle(homing(true));
  EXPECT_LT(std::abs(plant.velocity_), 0.01) << "holds where it stopped";
  EXPECT_EQ(h.rig.node(0).od().get(0x6064) - before, true_counts(plant))
      << "still the unreferenced reading";
}

TEST_F(HomingTest, MethodZeroAndUnsupportedMethods) {
  add_incremental(0.0);
  boot(Mode::kHoming);
  EXPECT_EQ(h.sdo(1, false, 0x6098, 0, {1}).abort, ab::kValueRange) << "needs a limit switch";
  EXPECT_EQ(h.sdo(1, false, 0x6098, 0, {19}).abort, ab::kValueRange) << "needs a home switch";
  EXPECT_EQ(h.sdo(1, false, 0x6099, 2, RigHarness::le(0, 4)).abort, ab::kValueRange);
  std::vector<double> v;
  const auto fb = run_homing(50, &v);  // 0x6098 = 0: nothing to home on
  EXPECT_TRUE(fb.homing_error);
  EXPECT_FALSE(h.rig.node(0).referenced());
}

TEST_F(HomingTest, HomingAndLimitsAllocateNothingInTheCycle) {
  if (!test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting unavailable (sanitizer)";
  add_incremental(-1.0);
  cia402::DriveConfig dc;
  dc.homing = cia402::HomingConfig{cia402::homing_method::kIndexPositive, 4.0, 2.0, 50.0, 0};
  dc.position_limits = cia402::PositionLimits{-3.0, 3.0};
  boot(Mode::kHoming, 1, dc);
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 30, homing(false)));
  const DriveCommand c = homing(true)(0);
  std::size_t allocations = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 600; ++k) {  // search, index, stop, hold
      h.master->process_rx(h.now());
      h.drives[0].write(c, h.master->feedback(0), h.master->command(0));
      h.master->send_cycle(h.now());
      h.rig.step(h.cycle_s);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(h.rig.node(0).referenced());
  EXPECT_TRUE(h.rig.node(0).statusword() & cia402::sw::kHomingAttained);
}

}  // namespace
}  // namespace jointd::rig
