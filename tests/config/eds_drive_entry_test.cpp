#include "config/eds_drive_entry.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "config/canopen_loader.hpp"
#include "config/canopen_writer.hpp"

namespace jointd::config {
namespace {

const std::string kCorpus = std::string(JOINTD_SOURCE_DIR) + "/config/eds/";

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The entry as jointctl canopen eds prints it, inside a canopen: section.
std::string printed(const EdsDriveEntry& e) {
  std::ostringstream os;
  os << "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n      uri: loopback://can0\n"
        "      drives:\n";
  write_drive_entry(os, e.node, e.drive, 8, e.comments);
  return os.str();
}

bool maps(const std::vector<canopen::PdoConfig>& pdos, std::uint16_t index, std::uint8_t sub = 0) {
  for (const auto& p : pdos)
    for (const auto& x : p.entries)
      if (x.index == index && x.sub == sub) return true;
  return false;
}

// Imported, printed, loaded by the canopen loader, printed again: the same text.
CanopenConfig loads_back(const EdsDriveEntry& e) {
  const std::string text = printed(e);
  const CanopenConfig c = load_canopen_string(text, "imported.yaml");
  EdsDriveEntry again = e;
  again.node = c.buses[0].nodes[0];
  again.drive = c.drives[0][0];
  EXPECT_EQ(printed(again), text);
  return c;
}

TEST(EdsDriveEntry, ServoWithCspDefaultMaps) {
  const Eds eds = load_eds(kCorpus + "acme-ax402.eds");
  const EdsDriveEntry e = drive_entry_from_eds(eds, {"j1", 3, std::nullopt});
  EXPECT_TRUE(e.problems.empty()) << e.problems.front();
  const CanopenConfig c = loads_back(e);
  const canopen::NodeConfig& n = c.buses[0].nodes[0];
  const cia402::DriveConfig& d = c.drives[0][0];
  EXPECT_EQ(n.name, "j1");
  EXPECT_EQ(n.id, 3);
  EXPECT_EQ(n.expected_device_type, 0x00020192u);
  EXPECT_EQ(n.expected_vendor, 0x000A1B2Cu);
  EXPECT_EQ(n.expected_product, 0x00004020u);
  EXPECT_EQ(d.mode, cia402::Mode::kCyclicPosition);
  ASSERT_EQ(n.rpdos.size(), 1u);
  EXPECT_EQ(n.rpdos[0].number, 1);  // the EDS's default RPDO1 already carries both
  EXPECT_EQ(n.rpdos[0].transmission_type, 1);
  EXPECT_TRUE(maps(n.rpdos, 0x6040) && maps(n.rpdos, 0x607A));
  ASSERT_EQ(n.tpdos.size(), 1u);
  EXPECT_TRUE(maps(n.tpdos, 0x6041) && maps(n.tpdos, 0x6064) && maps(n.tpdos, 0x6077));
  EXPECT_NEAR(d.scaling.counts_per_rad * 2 * M_PI, 131072.0, 1e-6);
  EXPECT_DOUBLE_EQ(d.scaling.rated_torque_nm, 2.4);
  EXPECT_EQ(d.quick_stop_option, 2);
  const std::string text = printed(e);
  EXPECT_NE(text.find("# default RPDO2 (disabled, type 255): controlword 0x6040, target_velocity "
                      "0x60FF"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("0x6502 supported modes 0x000003A5: csp csv cst homing"), std::string::npos);
}

TEST(EdsDriveEntry, ServoWithFactorGroupAndOtherDefaultMaps) {
  const Eds eds = load_eds(kCorpus + "nordhaven-nds2.eds");
  const EdsDriveEntry csv = drive_entry_from_eds(eds, {"j4", 4, cia402::Mode::kCyclicVelocity});
  EXPECT_TRUE(csv.problems.empty());
  const CanopenConfig c = loads_back(csv);
  const canopen::NodeConfig& n = c.buses[0].nodes[0];
  EXPECT_EQ(c.drives[0][0].mode, cia402::Mode::kCyclicVelocity);
  ASSERT_EQ(n.rpdos.size(), 1u);
  EXPECT_EQ(n.rpdos[0].number, 4) << "the default RPDO4 carries controlword + target velocity";
  EXPECT_TRUE(maps(n.rpdos, 0x60FF));
  ASSERT_EQ(n.tpdos.size(), 1u);
  EXPECT_EQ(n.tpdos[0].number, 3);
  // 0x6092 feed 1048576 per shaft rev, gear 1:1 -> 1048576 position units per motor rev.
  EXPECT_NEAR(c.drives[0][0].scaling.counts_per_rad * 2 * M_PI, 1048576.0, 1e-6);
  EXPECT_DOUBLE_EQ(c.drives[0][0].scaling.rated_torque_nm, 1.27);
  EXPECT_EQ(n.expected_revision, 0x00020005u);
}

TEST(EdsDriveEntry, ValveIsACia301NodeWithItsDefaultMaps) {
  const Eds eds = load_eds(kCorpus + "pv408-valve.eds");
  const EdsDriveEntry e = drive_entry_from_eds(eds, {"valve1", 10, std::nullopt});
  EXPECT_TRUE(e.problems.empty());
  const CanopenConfig c = loads_back(e);
  const canopen::NodeConfig& n = c.buses[0].nodes[0];
  EXPECT_EQ(n.expected_device_type, 0x00010198u);
  EXPECT_FALSE(is_cia402(n));
  EXPECT_TRUE(n.extra_writes.empty());
  EXPECT_TRUE(maps(n.rpdos, 0x6300, 1)) << "spool position set point";
  EXPECT_TRUE(maps(n.tpdos, 0x6301, 1)) << "spool position actual value";
  EXPECT_NE(printed(e).find("CiA 408 fluid power (valve): booted at the CiA 301 layer only"),
            std::string::npos);
}

TEST(EdsDriveEntry, WhatJointdCannotRunIsAProblemWithFileAndLine) {
  // The same servo with its target position not PDO-mappable, and no rated torque.
  std::string text = file_text(kCorpus + "acme-ax402.eds");
  text = std::regex_replace(text, std::regex(R"((\[607A\][^\[]*PDOMapping=)1)"), "$010");
  text = std::regex_replace(text, std::regex(R"((\[6076\][^\[]*DefaultValue=)2400)"), "$010");
  const Eds eds = load_eds_string(text, "edited.eds");
  const EdsDriveEntry csp = drive_entry_from_eds(eds, {"j1", 1, cia402::Mode::kCyclicPosition});
  ASSERT_EQ(csp.problems.size(), 1u);
  const EdsObject* target = eds.find(0x607A);
  EXPECT_EQ(csp.problems[0], "edited.eds: 0x607A target position is not PDO-mappable (edited.eds:" +
                                 std::to_string(target->line) + ": PDOMapping=0)");
  // Without a mode asked for, the first mode whose target is mappable: csv.
  const EdsDriveEntry any = drive_entry_from_eds(eds, {"j1", 1, std::nullopt});
  EXPECT_TRUE(any.problems.empty());
  EXPECT_EQ(any.drive.mode, cia402::Mode::kCyclicVelocity);
  EXPECT_NE(printed(any).find("# PLACEHOLDER rated_torque"), std::string::npos);
}

TEST(EdsDriveEntry, FactorsGiveCountsPerRevolution) {
  DriveFactors f;
  EXPECT_FALSE(counts_per_rev(f));
  f.encoder_increments = 131072;
  f.encoder_revolutions = 1;
  EXPECT_EQ(counts_per_rev(f), 131072.0);
  f.feed = 360000;  // user units: 1/1000 degree of the output shaft
  f.feed_revolutions = 1;
  f.gear_motor = 50;  // 50:1 reducer in the drive's factor group
  f.gear_shaft = 1;
  EXPECT_EQ(counts_per_rev(f), 7200.0);
  f.rated_torque_mnm = 0;
  EXPECT_FALSE(rated_torque_nm(f));
}

}  // namespace
}  // namespace jointd::config
