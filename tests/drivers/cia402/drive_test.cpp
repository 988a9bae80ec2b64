// Every power state transition against the test slave, over the master's PDOs in virtual time.
#include "drivers/cia402/drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "tests/drivers/support/fixtures.hpp"

namespace jointd::cia402 {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class DriveRig : public ::testing::Test {
 protected:
  void SetUp() override { boot(Mode::kCyclicPosition); }
  void boot(Mode mode, std::optional<std::int16_t> quick_stop = 2,
            std::optional<HomingConfig> homing = std::nullopt) {
    const std::string hub = std::string("drive-") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                            std::to_string(static_cast<int>(mode)) +
                            std::to_string(quick_stop.value_or(-1)) + (homing ? "-homing" : "");
    rig_ = std::make_unique<test::VirtualRig>(hub);
    rig_->add_slaves(1);
    cfg_ = test::cia402_bus("can0", 1, mode);
    DriveConfig dc;
    dc.mode = mode;
    dc.quick_stop_option = quick_stop;
    dc.fault_reaction_option = 2;
    dc.scaling.counts_per_rad = 1000;
    dc.scaling.velocity_units_per_rad_s = 1000;
    dc.scaling.rated_torque_nm = 2.0;
    dc.homing = homing;
    cfg_.nodes[0].extra_writes = drive_boot_writes(dc);
    canopen::BootSequence seq(cfg_);
    rig_->run(
        kMs, 2'000 * kMs,
        [&](std::int64_t t) {
          can::CanFrame f;
          while (rig_->master_bus.receive(f, t) == can::BusResult::kOk) seq.on_frame(f, t);
          seq.step(t, rig_->master_bus);
        },
        [&] { return seq.finished(); });
    ASSERT_TRUE(seq.all_ok()) << seq.report_text();
    master_ = std::make_unique<canopen::Master>(cfg_, rig_->master_bus, 0.001);
    drive_ = Drive(dc);
  }
  // One 1 kHz cycle: master rx, the request, master tx, the slave reacts.
  void cycle(DriveRequest r, double target) {
    master_->process_rx(rig_->now);
    DriveCommand c;
    c.request = r;
    c.position = c.velocity = c.torque = target;
    drive_.write(c, master_->feedback(0), master_->command(0));
    master_->send_cycle(rig_->now);
    rig_->slaves.pump(rig_->now);
    rig_->now += kMs;
  }
  // Cycles with the request until `done` holds (max n cycles); true if it did.
  bool cycle_until(DriveRequest r, double target, const std::function<bool()>& done, int n) {
    for (int k = 0; k < n; ++k) {
      cycle(r, target);
      if (done()) return true;
    }
    return false;
  }
  // Cycles with `command` until the slave reaches `state` (max 20); returns the states passed.
  std::vector<PowerState> drive_to(DriveRequest r, PowerState state, double target = 0) {
    std::vector<PowerState> seen;
    for (int k = 0; k < 20; ++k) {
      cycle(r, target);
      const PowerState s = rig_->slaves.at(0).power();
      if (seen.empty() || seen.back() != s) seen.push_back(s);
      if (s == state) {
        // One more cycle so the master's feedback shows it too.
        master_->process_rx(rig_->now);
        break;
      }
    }
    return seen;
  }
  canopen::BusConfig cfg_;
  std::unique_ptr<test::VirtualRig> rig_;
  std::unique_ptr<canopen::Master> master_;
  Drive drive_;
};

using PS = PowerState;

TEST_F(DriveRig, EnableWalksTransitions2_3_4) {
  const auto seen = drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  EXPECT_EQ(seen, (std::vector<PS>{PS::kSwitchOnDisabled, PS::kReadyToSwitchOn, PS::kSwitchedOn,
                                   PS::kOperationEnabled}));
  // The drive samples its TPDOs at SYNC: the next one shows the master the state it reached.
  cycle(DriveRequest::kOperationEnabled, 0);
  master_->process_rx(rig_->now);
  EXPECT_EQ(drive_.read(master_->feedback(0)).state, PS::kOperationEnabled);
}

TEST_F(DriveRig, DisableOperationShutdownDisableVoltage_5_6_7_8_9_10) {
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  EXPECT_EQ(drive_to(DriveRequest::kSwitchedOn, PS::kSwitchedOn).back(), PS::kSwitchedOn);  // 5
  EXPECT_EQ(drive_to(DriveRequest::kDisabled, PS::kSwitchOnDisabled).back(),
            PS::kSwitchOnDisabled);  // 10
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  EXPECT_EQ(drive_to(DriveRequest::kDisabled, PS::kSwitchOnDisabled).back(),
            PS::kSwitchOnDisabled);  // 9
  drive_to(DriveRequest::kSwitchedOn, PS::kSwitchedOn);
  // 6 and 7 need a shutdown from switched on / ready: drive the controlword directly.
  master_->command(0)[canopen::slot::kControlword] = cw::kShutdown;
  master_->send_cycle(rig_->now);
  rig_->slaves.pump(rig_->now);
  EXPECT_EQ(rig_->slaves.at(0).power(), PS::kReadyToSwitchOn);  // 6
  master_->command(0)[canopen::slot::kControlword] = cw::kDisableVoltage;
  master_->send_cycle(rig_->now);
  rig_->slaves.pump(rig_->now);
  EXPECT_EQ(rig_->slaves.at(0).power(), PS::kSwitchOnDisabled);  // 7
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  master_->command(0)[canopen::slot::kControlword] = cw::kShutdown;
  master_->send_cycle(rig_->now);
  rig_->slaves.pump(rig_->now);
  EXPECT_EQ(rig_->slaves.at(0).power(), PS::kReadyToSwitchOn);  // 8
}

TEST_F(DriveRig, QuickStopRampsThenDisables_11_12) {
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  const auto seen = drive_to(DriveRequest::kQuickStop, PS::kSwitchOnDisabled);
  EXPECT_EQ(seen, (std::vector<PS>{PS::kQuickStopActive, PS::kSwitchOnDisabled}))
      << "option 2: quick-stop ramp, then switch on disabled";
}

TEST_F(DriveRig, QuickStopOption6StaysAndReenables_16) {
  boot(Mode::kCyclicPosition, 6);
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  drive_to(DriveRequest::kQuickStop, PS::kQuickStopActive);
  for (int k = 0; k < 10; ++k) drive_to(DriveRequest::kQuickStop, PS::kQuickStopActive);
  EXPECT_EQ(rig_->slaves.at(0).power(), PS::kQuickStopActive) << "options 5..8 stay in quick stop";
  EXPECT_EQ(rig_->slaves.at(0).get_u32(0x605A, 0), 6u) << "option code written at boot";
  EXPECT_EQ(drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled).back(),
            PS::kOperationEnabled);
}

TEST_F(DriveRig, FaultReactionFaultAndResetByBit7Edge_13_14_15) {
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  rig_->slaves.at(0).inject_fault(0x7305, rig_->now, rig_->slave_bus);
  const auto seen = drive_to(DriveRequest::kOperationEnabled, PS::kFault);
  EXPECT_EQ(seen.front(), PS::kFaultReactionActive);  // 13
  EXPECT_EQ(seen.back(), PS::kFault);                 // 14
  for (int k = 0; k < 5; ++k) drive_to(DriveRequest::kOperationEnabled, PS::kSwitchOnDisabled);
  EXPECT_EQ(rig_->slaves.at(0).power(), PS::kFault) << "no reset without a request";
  rig_->slaves.at(0).clear_fault_cause();
  drive_.request_fault_reset();
  const auto after = drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  EXPECT_EQ(after.front(), PS::kFault);
  EXPECT_EQ(after.back(), PS::kOperationEnabled) << "15, then 2, 3, 4";
  EXPECT_EQ(drive_.machine().faults_seen(), 1u);
}

// The slave's drive moves its axis there through its own loops: within one count (1 mrad).
TEST_F(DriveRig, CspFollowsPositionInSiUnits) {
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  const auto there = [&] {
    return std::abs(rig_->slaves.at(0).position() - 1500) <= 1 &&
           std::abs(drive_.read(master_->feedback(0)).position - 1.5) <= 1e-3 + 1e-9;
  };
  EXPECT_TRUE(cycle_until(DriveRequest::kOperationEnabled, 1.5, there, 1000))
      << rig_->slaves.at(0).position();
}

TEST_F(DriveRig, CstCommandsTorqueInPerMille) {
  boot(Mode::kCyclicTorque);
  EXPECT_EQ(rig_->slaves.at(0).get_u32(0x6060, 0), 10u);
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  drive_to(DriveRequest::kOperationEnabled, PS::kSwitchOnDisabled, 0.5);
  EXPECT_EQ(rig_->slaves.at(0).torque(), 250) << "0.5 N·m of 2 N·m rated";
  EXPECT_NEAR(drive_.read(master_->feedback(0)).torque, 0.5, 1e-9);
}

TEST_F(DriveRig, CsvCommandsVelocity) {
  boot(Mode::kCyclicVelocity);
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  const auto there = [&] { return std::abs(rig_->slaves.at(0).velocity() + 3000) <= 1; };
  EXPECT_TRUE(cycle_until(DriveRequest::kOperationEnabled, -3.0, there, 1000))
      << rig_->slaves.at(0).velocity();
}

// Method 37: the current position is home (without a method the drive reports a homing error).
TEST_F(DriveRig, HomingOnRequest) {
  boot(Mode::kCyclicPosition, 2, HomingConfig{homing_method::kCurrentPosition, 1.0, 0.5, 10.0, 0});
  drive_to(DriveRequest::kOperationEnabled, PS::kOperationEnabled);
  DriveFeedback fb;
  for (int k = 0; k < 30 && !fb.homing_attained; ++k) {
    master_->process_rx(rig_->now);
    DriveCommand c;
    c.request = DriveRequest::kOperationEnabled;
    c.mode = Mode::kHoming;
    c.start_homing = true;
    drive_.write(c, master_->feedback(0), master_->command(0));
    master_->send_cycle(rig_->now);
    rig_->slaves.pump(rig_->now);
    rig_->now += kMs;
    fb = drive_.read(master_->feedback(0));
  }
  EXPECT_TRUE(fb.homing_attained);
  EXPECT_EQ(fb.mode_display, Mode::kHoming);
}

TEST(DriveConfig, OptionCodesAreRangeChecked) {
  DriveConfig c;
  c.quick_stop_option = 9;
  EXPECT_THROW(drive_boot_writes(c), std::invalid_argument);
  c.quick_stop_option = 5;
  c.fault_reaction_option = 7;
  EXPECT_THROW(drive_boot_writes(c), std::invalid_argument);
  c.fault_reaction_option = 1;
  const auto w = drive_boot_writes(c);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].index, 0x605A);
  EXPECT_EQ(w[2].index, 0x6060);
  EXPECT_EQ(w[2].data, (std::vector<std::uint8_t>{8}));
}

TEST(DriveBootWrites, QuickStopDecelerationHomingAndLimitsInDriveUnits) {
  DriveConfig c;
  c.scaling.counts_per_rad = 1000.0;
  c.scaling.velocity_units_per_rad_s = 100.0;
  c.quick_stop_deceleration = 50.0;
  c.homing = HomingConfig{homing_method::kIndexPositive, 2.0, 0.5, 20.0, -300};
  c.position_limits = PositionLimits{-1.5, 2.0};
  const auto w = drive_boot_writes(c);
  auto find = [&](std::uint16_t i, std::uint8_t s) {
    for (const auto& x : w)
      if (x.index == i && x.sub == s) return x.data;
    ADD_FAILURE() << std::hex << i << ":" << int(s) << " not written";
    return std::vector<std::uint8_t>{};
  };
  auto le32 = [](std::int32_t v) {
    const auto u = static_cast<std::uint32_t>(v);
    return std::vector<std::uint8_t>{
        static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(u >> 8),
        static_cast<std::uint8_t>(u >> 16), static_cast<std::uint8_t>(u >> 24)};
  };
  EXPECT_EQ(find(0x6085, 0), le32(5000)) << "velocity units per second";
  EXPECT_EQ(find(0x6098, 0), (std::vector<std::uint8_t>{34}));
  EXPECT_EQ(find(0x6099, 1), le32(200));
  EXPECT_EQ(find(0x6099, 2), le32(50));
  EXPECT_EQ(find(0x609A, 0), le32(2000));
  EXPECT_EQ(find(0x607C, 0), le32(-300));
  EXPECT_EQ(find(0x607D, 1), le32(-1500));
  EXPECT_EQ(find(0x607D, 2), le32(2000));
  c.position_limits = PositionLimits{2.0, 1.0};
  EXPECT_THROW(drive_boot_writes(c), std::invalid_argument);
  c.position_limits.reset();
  c.homing->zero_speed = 0.0;
  EXPECT_THROW(drive_boot_writes(c), std::invalid_argument);
  c.homing.reset();
  c.quick_stop_deceleration = -1.0;
  EXPECT_THROW(drive_boot_writes(c), std::invalid_argument);
}

}  // namespace
}  // namespace jointd::cia402
