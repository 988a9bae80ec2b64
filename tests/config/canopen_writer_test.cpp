#include "config/canopen_writer.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "config/canopen_loader.hpp"

namespace jointd::config {
namespace {

// `entries` (drive list items at indent 8) in a one-bus canopen: section.
std::string section_with(const std::string& entries) {
  return "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n      uri: loopback://can0\n"
         "      drives:\n" +
         entries;
}

std::string written(const canopen::NodeConfig& n, const cia402::DriveConfig& d) {
  std::ostringstream os;
  write_drive_entry(os, n, d, 8, {"a comment line"});
  return os.str();
}

void expect_same(const canopen::NodeConfig& a, const cia402::DriveConfig& da,
                 const canopen::NodeConfig& b, const cia402::DriveConfig& db) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.expected_device_type, b.expected_device_type);
  EXPECT_EQ(a.expected_vendor, b.expected_vendor);
  EXPECT_EQ(a.expected_product, b.expected_product);
  EXPECT_EQ(a.expected_revision, b.expected_revision);
  EXPECT_EQ(a.heartbeat_producer_s, b.heartbeat_producer_s);
  EXPECT_EQ(a.heartbeat_timeout_s, b.heartbeat_timeout_s);
  EXPECT_EQ(a.master_timeout_s, b.master_timeout_s);
  EXPECT_EQ(a.timeouts.boot_up_s, b.timeouts.boot_up_s);
  EXPECT_EQ(a.timeouts.sdo_retries, b.timeouts.sdo_retries);
  for (const auto& [pa, pb] : {std::pair{&a.rpdos, &b.rpdos}, std::pair{&a.tpdos, &b.tpdos}}) {
    ASSERT_EQ(pa->size(), pb->size());
    for (std::size_t i = 0; i < pa->size(); ++i) {
      EXPECT_EQ((*pa)[i].number, (*pb)[i].number);
      EXPECT_EQ((*pa)[i].transmission_type, (*pb)[i].transmission_type);
      EXPECT_EQ((*pa)[i].cob_id, (*pb)[i].cob_id);
      ASSERT_EQ((*pa)[i].entries.size(), (*pb)[i].entries.size());
      for (std::size_t k = 0; k < (*pa)[i].entries.size(); ++k) {
        const auto &x = (*pa)[i].entries[k], &y = (*pb)[i].entries[k];
        EXPECT_TRUE(x.index == y.index && x.sub == y.sub && x.bits == y.bits &&
                    x.is_signed == y.is_signed);
      }
    }
  }
  EXPECT_EQ(da.mode, db.mode);
  EXPECT_EQ(da.quick_stop_option, db.quick_stop_option);
  EXPECT_EQ(da.fault_reaction_option, db.fault_reaction_option);
  EXPECT_EQ(da.abort_connection_option, db.abort_connection_option);
  EXPECT_NEAR(da.scaling.counts_per_rad, db.scaling.counts_per_rad,
              1e-9 * da.scaling.counts_per_rad);
  EXPECT_NEAR(da.scaling.velocity_units_per_rad_s, db.scaling.velocity_units_per_rad_s,
              1e-9 * da.scaling.velocity_units_per_rad_s);
  EXPECT_DOUBLE_EQ(da.scaling.rated_torque_nm, db.scaling.rated_torque_nm);
  EXPECT_EQ(da.homing.has_value(), db.homing.has_value());
  EXPECT_EQ(a.extra_writes.size(), b.extra_writes.size());
}

// Every drive of a file: written, read back, written again: the same config and the same text.
void round_trip(const CanopenConfig& c) {
  for (std::size_t b = 0; b < c.buses.size(); ++b)
    for (std::size_t k = 0; k < c.buses[b].nodes.size(); ++k) {
      const std::string text = written(c.buses[b].nodes[k], c.drives[b][k]);
      SCOPED_TRACE(text);
      const CanopenConfig back = load_canopen_string(section_with(text), "entry.yaml");
      ASSERT_EQ(back.buses[0].nodes.size(), 1u);
      expect_same(c.buses[b].nodes[k], c.drives[b][k], back.buses[0].nodes[0], back.drives[0][0]);
      EXPECT_EQ(written(back.buses[0].nodes[0], back.drives[0][0]), text);
    }
}

TEST(CanopenWriter, ShippedDriveEntriesRoundTrip) {
  round_trip(load_canopen(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml"));
}

TEST(CanopenWriter, EveryKeyRoundTrips) {
  round_trip(load_canopen_string(section_with(R"(        - name: joint1
          node: 7
          device_type: 0x00020192
          identity: {vendor: 0x000A1B2C, product: 0x4020, revision: 0x00030001}
          mode: cst
          quick_stop_option: 6
          fault_reaction_option: 1
          abort_connection_option: -2
          heartbeat: {producer: 0.02, timeout: 0.06, master_timeout: 0}
          boot: {boot_up_timeout: 3, sdo_timeout: 0.05, sdo_retries: 4, operational_timeout: 0.5}
          scaling: {counts_per_rev: 131072, velocity_units_per_rev_s: 8192, rated_torque: 2.4}
          homing: {method: 34, speed: 3.5, zero_speed: 0.7, acceleration: 50, offset: -100}
          rpdo:
            - {number: 2, transmission_type: 255, cob_id: 0x301, map: [controlword, target_torque]}
          tpdo:
            - {number: 1, map: [statusword, position_actual, torque_actual]}
            - {number: 3, transmission_type: 10, map: [velocity_actual, "0x2001:0/16s", "0x2002:3/8"]}
        - name: valve1
          node: 10
          device_type: 0x00010198
          rpdo: [{number: 1, map: [controlword, "0x6300:1/16s"]}]
)")));
}

TEST(CanopenWriter, NumbersReadBackExactly) {
  for (double v : {0.05, 0.15, 2.4, 1.27, 131072.0, 4096.0 / 3.0, 1e-7, 0.0})
    EXPECT_EQ(std::stod(yaml_number(v)), v) << yaml_number(v);
  EXPECT_EQ(yaml_number(0.05), "0.05");
  EXPECT_EQ(yaml_number(131072.0), "131072");
}

}  // namespace
}  // namespace jointd::config
