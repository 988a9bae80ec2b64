// Rig nodes described by an EDS (`drives: plants: drives: - eds:`): the dictionary, identity,
// defaults and PDO maps are the file's; the entries jointctl canopen eds prints for them boot
// through the master's BootSequence (what jointd runs at start) to operational, with PDOs flowing,
// and the CiA 408 valve is a CiA 301 node: it boots, its TPDO carries its own object, nothing
// moves.
#include "rig/sim/eds_node.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>

#include "config/canopen_writer.hpp"
#include "config/eds_drive_entry.hpp"
#include "drivers/can/loopback_bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/cob_id.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "rig/sim/configured_rig.hpp"

namespace jointd::rig {
namespace {

const std::string kCorpus = std::string(JOINTD_SOURCE_DIR) + "/config/eds/";

// A PDO mapping entry's value (index, sub, bits), as 0x1600.. / 0x1A00.. hold it.
constexpr std::int64_t m_pdo(std::uint16_t index, std::uint8_t sub, std::uint8_t bits) {
  return (std::int64_t{index} << 16) | (sub << 8) | bits;
}

struct Imported {
  const char* eds;
  const char* name;
  int node;
};
constexpr Imported kDevices[] = {{"acme-ax402.eds", "servo_a", 1},
                                 {"nordhaven-nds2.eds", "servo_b", 2},
                                 {"pv408-valve.eds", "valve1", 10}};

// A file with the three devices as jointctl canopen eds prints them, served from their EDS.
std::string imported_file(const std::string& tag) {
  std::ostringstream y;
  y << "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n      uri: loopback://" << tag
    << "\n      drives:\n";
  for (const Imported& d : kDevices) {
    const auto e =
        config::drive_entry_from_eds(config::load_eds(kCorpus + d.eds),
                                     {d.name, static_cast<std::uint8_t>(d.node), std::nullopt});
    EXPECT_TRUE(e.problems.empty()) << d.eds;
    config::write_drive_entry(y, e.node, e.drive, 8, e.comments);
  }
  y << "drives:\n  plants:\n    drives:\n";
  for (const Imported& d : kDevices)
    y << "      - {name: " << d.name << ", eds: " << kCorpus << d.eds << "}\n";
  const std::string file = std::string(JOINTD_BINARY_DIR) + "/eds_node_" + tag + "_" +
                           std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << y.str();
  return file;
}

TEST(EdsNode, DictionaryIdentityAndScalingComeFromTheEds) {
  const config::Eds eds = config::load_eds(kCorpus + "nordhaven-nds2.eds");
  DriveNodeOptions o;
  o.node = 4;
  o.counts_per_rev = 4096;
  apply_eds(eds, &o);
  EXPECT_TRUE(o.cia402);
  EXPECT_EQ(o.vendor, 0x00000E5Au);
  EXPECT_EQ(o.product, 0x0002D402u);
  EXPECT_EQ(o.counts_per_rev, 1048576) << "0x6092 feed / 0x6091 gear ratio, not the file's";
  EXPECT_DOUBLE_EQ(o.rated_torque_nm, 1.27);
  DcMotorAxis plant(DcMotorParams{}, CurrentLoopParams{1.0, 1000.0}, 0.0);
  DriveNode node(o, plant);
  EXPECT_EQ(node.od().get(0x1018, 1), 0x00000E5A);
  EXPECT_EQ(node.od().get(0x1400, 1), 0x204) << "$NODEID resolved";
  EXPECT_EQ(node.od().get(0x1A02, 2), m_pdo(0x6064, 0, 32)) << "the default TPDO3 map";
  EXPECT_EQ(node.od().get(0x6092, 1), 1048576);
  EXPECT_EQ(node.od().get(0x2101), 0120) << "a manufacturer object the rig did not have";
  EXPECT_FALSE(node.od().find(0x6076, 0)->mappable);
  EXPECT_EQ(node.od().get(0x6072), 3500);
}

TEST(EdsNode, TheValveIsACia301NodeOnlyItsObjects) {
  const config::Eds eds = config::load_eds(kCorpus + "pv408-valve.eds");
  DriveNodeOptions o;
  o.node = 10;
  apply_eds(eds, &o);
  EXPECT_FALSE(o.cia402);
  EXPECT_EQ(o.device_type, 0x00010198u);
  DcMotorAxis plant(DcMotorParams{}, CurrentLoopParams{1.0, 1000.0}, 0.0);
  DriveNode node(o, plant);
  EXPECT_EQ(node.od().find(0x6060, 0), nullptr) << "no CiA 402 mode object on a valve";
  EXPECT_EQ(node.od().find(0x6064, 0), nullptr);
  ASSERT_NE(node.od().find(0x6301, 1), nullptr);
  EXPECT_TRUE(node.od().find(0x6300, 1)->mappable);
  EXPECT_EQ(node.od().get(0x6043), 2) << "control mode: spool position closed loop";
}

// jointd's start-up boot (BootSequence) against the rig, in virtual time; then SYNCs: each node's
// synchronous TPDO arrives.
TEST(EdsNode, ImportedEntriesBootToOperationalWithPdos) {
  const std::string file = imported_file("eds-boot");
  can::LoopbackBus rig_bus("eds-boot"), master_bus("eds-boot");
  ConfiguredRig rig(file, {&rig_bus});
  const RigConfig cfg = load_rig(file);
  std::remove(file.c_str());
  canopen::BootSequence boot(cfg.canopen.buses[0]);
  Rig& r = rig.rig(0);
  boot.start(r.now_ns());
  for (int i = 0; i < 4000 && !boot.finished(); ++i) {
    r.step(0.001);
    can::CanFrame f;
    while (master_bus.receive(f, r.now_ns()) == can::BusResult::kOk) boot.on_frame(f, r.now_ns());
    boot.step(r.now_ns(), master_bus);
  }
  ASSERT_TRUE(boot.finished());
  EXPECT_TRUE(boot.all_ok()) << boot.report_text();
  for (const auto& rep : boot.reports()) EXPECT_LT(rep.elapsed_s, 1.0) << rep.name;
  ASSERT_EQ(r.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(r.node(k).nmt(), canopen::NmtState::kOperational) << k;
  // The valve's actual spool position, set in its dictionary, comes back in its TPDO1.
  r.find_node(10)->od().put(0x6301, 1, -1234);
  std::set<std::uint32_t> heard;
  std::int16_t spool = 0;
  for (int i = 0; i < 10; ++i) {
    master_bus.send(can::make_frame(canopen::kSyncCobId, {}));
    master_bus.flush();
    r.step(0.004);
    can::CanFrame f;
    while (master_bus.receive(f, r.now_ns()) == can::BusResult::kOk) {
      heard.insert(f.id);
      if (f.id == 0x18A && f.len >= 4)
        spool = static_cast<std::int16_t>(f.data[2] | (f.data[3] << 8));
    }
  }
  EXPECT_TRUE(heard.count(0x181) && heard.count(0x382) && heard.count(0x18A))
      << "servo A's TPDO1, servo B's TPDO3 (its default map with the position), the valve's TPDO1";
  EXPECT_EQ(spool, -1234);
  EXPECT_EQ(r.find_node(10)->power(), cia402::PowerState::kNotReadyToSwitchOn)
      << "no device state machine runs on the valve";
}

}  // namespace
}  // namespace jointd::rig
