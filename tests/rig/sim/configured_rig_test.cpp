// The rig a robot file describes: an incremental encoder in the file's transmission section
// makes that drive count from an unknown value until homed; absolute ones are referenced.
// The hydraulic arm's valves drive one coupled chain (the lift holds the reach against gravity;
// the transducers read the true pistons), and the mixed arm serves valves, a CiA 402 wrist and
// a CiA 406 encoder side by side.
#include "rig/sim/configured_rig.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "config/canopen_loader.hpp"
#include "drivers/can/loopback_bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "drivers/cia402/drive.hpp"
#include "drivers/cia408/valve.hpp"

namespace jointd::rig {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// arcwelder5 with the waist's encoder made incremental (index at φ = 0.25), and `extra` keys
// added to its drives: plants: section.
std::string arc_welder_with_incremental_waist(const std::string& extra) {
  std::string text = read(std::string(JOINTD_SOURCE_DIR) + "/config/robots/arcwelder5.yaml");
  const std::string absolute = "encoder: {type: absolute, counts_per_rev: 8192}";
  const auto at = text.find(absolute);  // the waist's
  EXPECT_NE(at, std::string::npos);
  text.replace(at, absolute.size(),
               "encoder: {type: incremental, counts_per_rev: 8192, home_position: 0.25}");
  const std::string plants = "\n  plants:\n";
  EXPECT_NE(text.find(plants), std::string::npos);
  text.insert(text.find(plants) + plants.size(), extra);
  const std::string file = "/tmp/configured_rig_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << text;
  return file;
}

double shaft_counts(const DriveNode& n) {
  return std::floor(n.measured().position * n.scaling().counts_per_rad);
}

TEST(ConfiguredRig, IncrementalEncoderInTheTransmissionStartsUnreferencedWhenAsked) {
  const std::string file =
      arc_welder_with_incremental_waist("    incremental_encoders: unreferenced\n");
  can::LoopbackBus bus("configured-rig-incremental");
  ConfiguredRig rig(file, {&bus});
  std::remove(file.c_str());
  ASSERT_GE(rig.rig(0).size(), 2u);
  DriveNode& waist = rig.rig(0).node(0);
  EXPECT_FALSE(waist.referenced());
  EXPECT_TRUE(rig.rig(0).node(1).referenced());
  // The waist reads far from its shaft's counts; the absolute lower arm reads them.
  EXPECT_GT(std::abs(static_cast<double>(waist.od().get(0x6064)) - shaft_counts(waist)), 100.0);
  const DriveNode& lower = rig.rig(0).node(1);
  EXPECT_NEAR(static_cast<double>(lower.od().get(0x6064)), shaft_counts(lower), 1.0);
}

// By default every encoder reads referenced (what jointd assumes until it homes the arm).
TEST(ConfiguredRig, EncodersReadReferencedByDefault) {
  const std::string file = arc_welder_with_incremental_waist("");
  can::LoopbackBus bus("configured-rig-default");
  ConfiguredRig rig(file, {&bus});
  std::remove(file.c_str());
  const DriveNode& waist = rig.rig(0).node(0);
  EXPECT_TRUE(waist.referenced());
  EXPECT_NEAR(static_cast<double>(waist.od().get(0x6064)), shaft_counts(waist), 1.0);
}

// An arm axis' drive: the loops and torque limit the file gives win over those the rig sizes on
// the rotor (issue 15: they were overwritten with constants); the others stay sized.
TEST(ConfiguredRig, TheFilesLoopsWinOnAnArmAxis) {
  const std::string file = arc_welder_with_incremental_waist(
      "    drives:\n"
      "      - {name: waist, max_torque: 2.5,\n"
      "         loops: {position_p: 12, velocity_p: 0.7, velocity_i: 3}}\n"
      "      - {name: lower_arm, loops: {position_p: 18}}\n");
  can::LoopbackBus bus("configured-rig-loops");
  ConfiguredRig rig(file, {&bus});
  std::remove(file.c_str());
  ASSERT_NE(rig.arm(), nullptr);
  const DriveNodeOptions& waist = rig.rig(0).node(0).options();
  EXPECT_DOUBLE_EQ(waist.position_loop.pgain, 12.0);
  EXPECT_DOUBLE_EQ(waist.velocity_loop.pgain, 0.7);
  EXPECT_DOUBLE_EQ(waist.velocity_loop.igain, 3.0);
  EXPECT_DOUBLE_EQ(waist.max_torque_nm, 2.5);
  // lower_arm: the file's position loop; velocity loop and limit sized on its rotor.
  const DriveNodeOptions& lower = rig.rig(0).node(1).options();
  ASSERT_TRUE(rig.config().plants);
  const DcMotorParams& m = rig.config().plants->axes[1].electric.motor;
  EXPECT_DOUBLE_EQ(lower.position_loop.pgain, 18.0);
  EXPECT_DOUBLE_EQ(lower.velocity_loop.pgain, 200.0 * m.rotor_inertia);
  EXPECT_DOUBLE_EQ(lower.velocity_loop.igain, 20.0 * lower.velocity_loop.pgain);
  EXPECT_DOUBLE_EQ(lower.max_torque_nm, m.torque_constant * m.current_limit);
  // A third axis the file says nothing about: all sized on the rotor.
  EXPECT_DOUBLE_EQ(rig.rig(0).node(2).options().position_loop.pgain, 30.0);
}

TEST(ConfiguredRig, IncrementalEncodersKeyIsChecked) {
  const std::string file =
      arc_welder_with_incremental_waist("    incremental_encoders: sometimes\n");
  can::LoopbackBus bus("configured-rig-bad");
  try {
    ConfiguredRig rig(file, {&bus});
    ADD_FAILURE() << "accepted incremental_encoders: sometimes";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("incremental_encoders"), std::string::npos) << what;
    EXPECT_NE(what.find("sometimes"), std::string::npos) << what;
  }
  std::remove(file.c_str());
}

// A robot file's bus in virtual time: the drivers' boot sequence and master against the rig the
// file describes, every valve a cia408::Valve and every CiA 402 node a cia402::Drive.
struct FileBus {
  explicit FileBus(const std::string& robot, const std::string& hub)
      : file(std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + robot + ".yaml"),
        master_bus(hub),
        rig_bus(hub),
        rig(file, {&rig_bus}),
        cc(config::load_canopen(file)) {}
  void boot() {
    const canopen::BusConfig& cfg = cc.buses[0];
    canopen::BootSequence seq(cfg);
    seq.start(rig.rig(0).now_ns());
    for (int k = 0; k < 5000 && !seq.finished(); ++k) {
      const std::int64_t t = rig.rig(0).now_ns();
      can::CanFrame f;
      while (master_bus.receive(f, t) == can::BusResult::kOk) seq.on_frame(f, t);
      seq.step(t, master_bus);
      rig.rig(0).step(0.001);
    }
    ASSERT_TRUE(seq.all_ok()) << seq.report_text();
    master = std::make_unique<canopen::Master>(cfg, master_bus, rig.cycle());
    for (std::size_t i = 0; i < cfg.nodes.size(); ++i) {
      valves.emplace_back(cc.valves[0][i].value_or(cia408::ValveConfig{}));
      drives.emplace_back(cc.drives[0][i]);
      if (!cc.valves[0][i]) continue;
      const auto& t = cc.valves[0][i]->transducer;
      const int enc = t.source == cia408::TransducerSource::kNode ? master->node_index(t.node) : -1;
      std::string e;
      ASSERT_TRUE(valves[i].bind(
          master->slots(i), enc >= 0 ? &master->slots(static_cast<std::size_t>(enc)) : nullptr, &e))
          << e;
    }
  }
  // One cycle: valves get their spool (per node index), CiA 402 drives hold `position`.
  void cycle(cia408::ValveRequest r, const std::vector<double>& spool, double position = 0) {
    const std::int64_t t = rig.rig(0).now_ns();
    master->process_rx(t);
    for (std::size_t i = 0; i < valves.size(); ++i) {
      if (cc.valves[0][i])
        valves[i].write({r, i < spool.size() ? spool[i] : 0.0, 0}, master->feedback(i),
                        master->command(i));
      else if (cc.drives[0][i].mode == cia402::Mode::kCyclicPosition &&
               cc.buses[0].nodes[i].expected_device_type.value_or(0x192) % 0x10000 == 402)
        drives[i].write({cia402::DriveRequest::kOperationEnabled, std::nullopt, position},
                        master->feedback(i), master->command(i));
    }
    master->send_cycle(t);
    rig.rig(0).step(rig.cycle());
  }
  cia408::ValveFeedback valve(std::size_t i, std::size_t encoder = 0) const {
    const canopen::ProcessData* e = encoder ? &master->feedback(encoder) : nullptr;
    return valves[i].read(master->feedback(i), e);
  }
  std::string file;
  can::LoopbackBus master_bus, rig_bus;
  ConfiguredRig rig;
  config::CanopenConfig cc;
  std::unique_ptr<canopen::Master> master;
  std::vector<cia408::Valve> valves;
  std::vector<cia402::Drive> drives;
};

TEST(ConfiguredRig, Hydraulic2ValvesDriveOneChainUnderGravity) {
  FileBus b("hydraulic2", "configured-rig-hydraulic2");
  const HydraulicArmAxes* arm = b.rig.hydraulic_arm();
  ASSERT_NE(arm, nullptr);
  ASSERT_EQ(b.rig.rig(0).size(), 2u);
  b.boot();
  // DISABLED (fail-safe: spool centred) for 1 s: the lift's closed chambers hold both links.
  for (int k = 0; k < 500; ++k) b.cycle(cia408::ValveRequest::kDisabled, {});
  EXPECT_EQ(b.valve(0).state, cia408::DeviceState::kDisabled);
  EXPECT_LT(std::abs(arm->state().q[0]), 5e-4) << "the lift sagged";
  // ACTIVE, a P loop in the test on the lift's transducer (no jointd here): 50 mm up.
  for (int k = 0; k < 2000; ++k) {
    const double y = b.valve(0).position;
    b.cycle(cia408::ValveRequest::kActive, {std::clamp(8.0 * (0.05 - y), -1.0, 1.0), 0.0});
  }
  EXPECT_EQ(b.valve(0).state, cia408::DeviceState::kActive);
  EXPECT_NEAR(arm->state().q[0], 0.05, 2e-3) << "the true piston";
  // The transducer reads the true piston (10 µm counts) at the last SYNC.
  EXPECT_NEAR(b.valve(0).position, arm->state().q[0], 1e-4);
  EXPECT_LT(std::abs(arm->state().q[1]), 1e-3) << "the reach, centred, stayed";
  // The chain carries the load: the lift's chambers differ by the weight over the area.
  const double weight = (300 + 150) * 9.81;
  EXPECT_NEAR((arm->state().p1[0] - arm->state().p2[0]) * 3.1e-3, weight, 0.05 * weight);
}

TEST(ConfiguredRig, MixedArmServesValvesAServoAndAnEncoderNode) {
  FileBus b("mixed3", "configured-rig-mixed3");
  EXPECT_EQ(b.rig.hydraulic_arm(), nullptr) << "each on its own plant";
  ASSERT_EQ(b.rig.rig(0).size(), 4u);
  b.boot();
  const std::size_t reach = 1, wrist = 2, scale = 3;
  for (int k = 0; k < 500; ++k) b.cycle(cia408::ValveRequest::kActive, {0.0, 0.1}, 0.5);
  EXPECT_EQ(b.valve(0).state, cia408::DeviceState::kActive);
  EXPECT_EQ(b.valve(reach, scale).state, cia408::DeviceState::kActive);
  const DriveNode* encoder = b.rig.rig(0).find_node(12);
  ASSERT_NE(encoder, nullptr);
  // The reach ran out on 10 % spool — at about c1·x/A = 0.667 m²/s · 0.1 mm / 1.6e-3 m²
  // ≈ 42 mm/s for the second — and its encoder node (5 µm counts from 1 000 000) reads it.
  const double true_reach = encoder->measured().position;
  EXPECT_GT(true_reach, 0.035);
  EXPECT_LT(true_reach, 0.045);
  EXPECT_NEAR(b.valve(reach, scale).position, true_reach, 2e-4);
  EXPECT_EQ(b.rig.rig(0).find_node(1)->od().get(0x6041),
            cia408::sw::for_state(cia408::DeviceState::kActive));
  // The wrist's servo in CSP holds its 0.5 rad.
  const auto w = b.drives[wrist].read(b.master->feedback(wrist));
  EXPECT_EQ(w.state, cia402::PowerState::kOperationEnabled);
  EXPECT_NEAR(w.position, 0.5, 0.01);
  // The encoder node fails: EMCY 0x7300 from node 12, its reading frozen while the reach runs on.
  std::string error;
  const auto f =
      parse_fault("transducer_failure:node=12:t=" + std::to_string(b.rig.rig(0).now()), &error);
  ASSERT_TRUE(f) << error;
  b.rig.rig(0).add_fault(*f);
  for (int k = 0; k < 5; ++k) b.cycle(cia408::ValveRequest::kActive, {0.0, 0.1}, 0.5);
  const double frozen = b.valve(reach, scale).position;
  for (int k = 0; k < 100; ++k) b.cycle(cia408::ValveRequest::kActive, {0.0, 0.1}, 0.5);
  EXPECT_EQ(b.valve(reach, scale).position, frozen);
  EXPECT_GT(encoder->measured().position, frozen + 0.005);
  bool emcy = false;
  for (std::size_t k = 0; k < b.master->emcy_log_size(); ++k)
    emcy |= b.master->emcy_log(k).node == 12 &&
            b.master->emcy_log(k).error_code == cia408::emcy_code::kTransducer;
  EXPECT_TRUE(emcy);
}

TEST(ConfiguredRig, AValveWithoutACylinderIsRefused) {
  std::string text = read(std::string(JOINTD_SOURCE_DIR) + "/config/robots/mixed3.yaml");
  // Without the drives: plants: drives: entries that give the valves their cylinders.
  const std::size_t drives = text.find("\ndrives:\n");
  ASSERT_NE(drives, std::string::npos);
  text.erase(drives, text.find("\ncontroller:") - drives);
  const std::string file = "/tmp/configured_rig_valve_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << text;
  can::LoopbackBus bus("configured-rig-no-cylinder");
  try {
    ConfiguredRig rig(file, {&bus});
    ADD_FAILURE() << "a valve served without a cylinder";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valve lift (node 1) needs a cylinder"), std::string::npos)
        << e.what();
  }
  std::remove(file.c_str());
}

}  // namespace
}  // namespace jointd::rig
