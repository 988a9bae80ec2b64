#include "config/canopen_loader.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "drivers/canopen/bus_budget.hpp"

namespace jointd::config {
namespace {

const char* kGood = R"(
canopen:
  cycle_rate: 500
  buses:
    - name: can0
      uri: udp://127.0.0.1:15001?local=15000
      sync_counter: 16
      tpdo_timeout_syncs: 5
      drives:
        - name: joint1
          node: 1
          mode: cst
          quick_stop_option: 6
          fault_reaction_option: 1
          heartbeat: {producer: 0.02, timeout: 0.06, master_timeout: 0.1}
          boot: {boot_up_timeout: 3, sdo_timeout: 0.05, sdo_retries: 4, operational_timeout: 0.5}
          scaling: {counts_per_rev: 131072, rated_torque: 2.4}
          rpdo:
            - {number: 1, map: [controlword, target_torque]}
          tpdo:
            - {number: 1, map: [statusword, position_actual, torque_actual]}
            - {number: 2, transmission_type: 10, map: [velocity_actual, "0x2001:0/16s"]}
        - name: joint2
          node: 2
          device_type: 0x00020192
          rpdo:
            - {number: 1, map: [controlword, target_position]}
)";

TEST(CanopenLoader, ReadsBusesDrivesPdosAndBootTimeouts) {
  const CanopenConfig c = load_canopen_string(kGood);
  EXPECT_EQ(c.cycle_rate_hz, 500);
  ASSERT_EQ(c.buses.size(), 1u);
  const canopen::BusConfig& b = c.buses[0];
  EXPECT_EQ(b.uri, "udp://127.0.0.1:15001?local=15000");
  EXPECT_EQ(b.sync_counter_overflow, 16);
  EXPECT_EQ(b.tpdo_timeout_syncs, 5u);
  ASSERT_EQ(b.nodes.size(), 2u);
  const canopen::NodeConfig& n = b.nodes[0];
  EXPECT_EQ(n.id, 1);
  EXPECT_EQ(n.timeouts.boot_up_s, 3);
  EXPECT_EQ(n.timeouts.sdo_retries, 4);
  EXPECT_EQ(n.heartbeat_timeout_s, 0.06);
  ASSERT_EQ(n.rpdos.size(), 1u);
  EXPECT_EQ(n.rpdos[0].entries[1].index, 0x6071);
  ASSERT_EQ(n.tpdos.size(), 2u);
  EXPECT_EQ(n.tpdos[1].transmission_type, 10);
  EXPECT_EQ(n.tpdos[1].entries[1].index, 0x2001);
  EXPECT_TRUE(n.tpdos[1].entries[1].is_signed);
  EXPECT_EQ(c.drives[0][0].mode, cia402::Mode::kCyclicTorque);
  EXPECT_NEAR(c.drives[0][0].scaling.counts_per_rad, 131072 / (2 * M_PI), 1e-9);
  // 0x605A, 0x605E, 0x6060 become boot writes.
  ASSERT_EQ(n.extra_writes.size(), 3u);
  EXPECT_EQ(n.extra_writes[0].index, 0x605A);
  EXPECT_EQ(n.extra_writes[2].data, (std::vector<std::uint8_t>{10}));
  std::ostringstream table;
  std::string errors;
  EXPECT_TRUE(canopen::check_bus_budgets(c.buses, c.cycle_rate_hz, table, &errors)) << errors;
}

std::string problems_of(const std::string& yaml) {
  try {
    load_canopen_string(yaml, "robot.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CanopenLoader, ReportsEveryProblemWithItsPlace) {
  const std::string e = problems_of(R"(
canopen:
  cycle_rate: 500
  buses:
    - name: can0
      uri: udp://10.1.1.1:15001?local=15000
      tpdo_timeout_syncs: 0
      drives:
        - name: joint1
          node: 1
          quick_stop_option: 9
          heartbeat: {producer: 0.1, timeout: 0.05}
          rpdo:
            - {number: 1, map: [controlword, target_positoin]}
        - name: joint2
          node: 1
          tpdo:
            - {number: 1, map: [statusword, position_actual, velocity_actual]}
          speling: 3
)");
  ASSERT_FALSE(e.empty());
  EXPECT_NE(e.find("robot.yaml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("127.0.0.0/8"), std::string::npos) << e;
  EXPECT_NE(e.find("quick_stop_option"), std::string::npos) << e;
  EXPECT_NE(e.find("tpdo_timeout_syncs"), std::string::npos) << e;
  EXPECT_NE(e.find("heartbeat.timeout longer than heartbeat.producer"), std::string::npos) << e;
  EXPECT_NE(e.find("target_positoin"), std::string::npos) << e;
  EXPECT_NE(e.find("a node id used once per bus"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 64 bits"), std::string::npos) << e;
  EXPECT_NE(e.find("speling"), std::string::npos) << e;
}

TEST(CanopenLoader, IdentityIsReadAndAValveGetsNoCia402Writes) {
  const CanopenConfig c = load_canopen_string(R"(
canopen:
  cycle_rate: 250
  buses:
    - name: can0
      uri: loopback://can0
      drives:
        - name: j1
          node: 1
          identity: {vendor: 0x000A1B2C, product: 0x4020}
          rpdo: [{number: 1, map: [controlword, target_position]}]
        - name: valve1
          node: 10
          device_type: 0x00010198
          rpdo: [{number: 1, map: [controlword, "0x6300:1/16s"]}]
)");
  const auto& n = c.buses[0].nodes;
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[0].expected_vendor, 0x000A1B2Cu);
  EXPECT_EQ(n[0].expected_product, 0x4020u);
  EXPECT_FALSE(n[0].expected_revision);
  EXPECT_TRUE(is_cia402(n[0]));
  EXPECT_FALSE(n[0].extra_writes.empty());  // 0x6060 mode at least
  EXPECT_FALSE(is_cia402(n[1]));
  EXPECT_TRUE(n[1].extra_writes.empty()) << "no CiA 402 object is written to a CiA 408 valve";
}

TEST(CanopenLoader, RefusesCia402KeysOnAnotherProfile) {
  const std::string e = problems_of(R"(
canopen:
  cycle_rate: 250
  buses:
    - name: can0
      uri: loopback://can0
      drives:
        - name: valve1
          node: 10
          device_type: 0x00010198
          mode: csp
          scaling: {counts_per_rev: 4096, rated_torque: 1}
)");
  EXPECT_NE(e.find("robot.yaml:11:17: canopen.buses[0].drives[0].mode: expected no CiA 402 key "
                   "on a device of profile 408 (device_type 0x00010198), found mode"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("found scaling"), std::string::npos) << e;
}

TEST(CanopenLoader, MissingSection) {
  EXPECT_NE(problems_of("robot: {}\n").find("a 'canopen:' section"), std::string::npos);
}

}  // namespace
}  // namespace jointd::config

namespace jointd::config {
namespace {

// A raw PDO entry's index is read as jointctl reads one: hex always, with or without 0x; a
// decimal-looking index of another length is refused, never taken as decimal.
TEST(CanopenLoader, RawPdoEntryIndicesAreHexAsOnTheCommandLine) {
  std::string text = kGood;
  const std::string raw = "\"0x2001:0/16s\"";
  text.replace(text.find(raw), raw.size(), "\"2001:0x00/16s\"");
  const CanopenConfig c = load_canopen_string(text);
  EXPECT_EQ(c.buses[0].nodes[0].tpdos[1].entries[1].index, 0x2001);
  text.replace(text.find("\"2001:0x00/16s\""), std::string("\"2001:0x00/16s\"").size(),
               "\"8193:0/16s\"");  // 0x2001 in decimal: now the hex index 0x8193
  EXPECT_EQ(load_canopen_string(text).buses[0].nodes[0].tpdos[1].entries[1].index, 0x8193);
  text.replace(text.find("\"8193:0/16s\""), std::string("\"8193:0/16s\"").size(), "\"24641:0/16\"");
  const std::string e = problems_of(text);
  EXPECT_NE(e.find("24641:0/16"), std::string::npos) << e;
  EXPECT_NE(e.find("index hex"), std::string::npos) << e;
}

}  // namespace
}  // namespace jointd::config

namespace jointd::config {
namespace {

const char* kValves = R"(
canopen:
  cycle_rate: 500
  buses:
    - name: can0
      uri: loopback://can0
      drives:
        - name: lift
          node: 1
          device_type: 0x00010198
          valve:
            control_mode: spool_open_loop
            spool_full_scale: 10000
            hold_spool: -0.02
            transducer: {counts_per_metre: 100000, zero: 50000}
          rpdo: [{number: 1, map: [device_control_word, spool_set_point]}]
          tpdo: [{number: 1, map: [device_status_word, spool_actual, axis_position_actual]}]
        - name: reach
          node: 2
          device_type: 0x00010198
          valve:
            control_mode: spool_closed_loop
            spool_full_scale: 16384
            set_point: "0x2100:1/16s"
            transducer: {counts_per_metre: 20000, node: 12}
          rpdo: [{number: 1, map: [device_control_word, "0x2100:1/16s"]}]
          tpdo: [{number: 1, map: [device_status_word]}]
        - name: reach_scale
          node: 12
          device_type: 0x00010196
          tpdo: [{number: 1, map: [position_value]}]
)";

TEST(CanopenLoader, ReadsValvesWithTheirModeScaleAndEntries) {
  const CanopenConfig c = load_canopen_string(kValves, "robot.yaml");
  ASSERT_EQ(c.valves.size(), 1u);
  ASSERT_EQ(c.valves[0].size(), 3u);
  ASSERT_TRUE(c.valves[0][0] && c.valves[0][1]);
  EXPECT_FALSE(c.valves[0][2]) << "the encoder is not a valve";
  const cia408::ValveConfig& lift = *c.valves[0][0];
  EXPECT_EQ(lift.mode, cia408::ControlMode::kSpoolOpenLoop);
  EXPECT_EQ(lift.scaling.spool_full_scale, 10000);
  EXPECT_EQ(lift.scaling.counts_per_unit, 100000);
  EXPECT_EQ(lift.scaling.zero_counts, 50000);
  EXPECT_DOUBLE_EQ(lift.hold_spool, -0.02);
  EXPECT_EQ(lift.transducer.source, cia408::TransducerSource::kValve);
  EXPECT_EQ(lift.transducer.entry.index, 0x6601);
  // Its boot writes: the PDO maps' objects by the valve table's names, then the profile's.
  const auto& n = c.buses[0].nodes[0];
  EXPECT_EQ(n.rpdos[0].entries[1].index, 0x6300);
  EXPECT_EQ(n.rpdos[0].entries[1].sub, 1);
  EXPECT_EQ(pdo_entry_name(n.tpdos[0].entries[2]), "axis_position_actual");
  ASSERT_EQ(n.extra_writes.size(), 3u);
  EXPECT_EQ(n.extra_writes[1].index, 0x6043);
  EXPECT_EQ(n.extra_writes[1].data, std::vector<std::uint8_t>{1});
  EXPECT_EQ(n.extra_writes[2].data, (std::vector<std::uint8_t>{0x38, 0xFF})) << "-200 of 10000";
  const cia408::ValveConfig& reach = *c.valves[0][1];
  EXPECT_EQ(reach.set_point.index, 0x2100) << "a vendor object as the set point";
  EXPECT_EQ(reach.transducer.source, cia408::TransducerSource::kNode);
  EXPECT_EQ(reach.transducer.node, 12);
  EXPECT_EQ(reach.transducer.entry.index, 0x6004);
  // The bus budget counts the valves' and the encoder's PDOs like any node's.
  const auto budget = canopen::compute_bus_budget(c.buses[0], c.cycle_rate_hz);
  int pdo_lines = 0;
  for (const auto& l : budget.lines) pdo_lines += l.what.find("PDO") != std::string::npos;
  EXPECT_EQ(pdo_lines, 5);
}

TEST(CanopenLoader, RefusesBadValvesWithTheirPlaceAndTheNearestName) {
  const auto edited = [](std::string from, std::string to) {
    std::string s = kValves;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const struct {
    std::string yaml, expected;
  } cases[] = {
      {edited("spool_open_loop", "spool_closed_lop"),
       "robot.yaml:12:27: canopen.buses[0].drives[0].valve.control_mode: expected one of "
       "'spool_open_loop' 'spool_closed_loop' 'axis_position' (did you mean "
       "'spool_closed_loop'?), found 'spool_closed_lop'"},
      {edited("spool_full_scale: 10000", "spool_full_scale: 40000"),
       "robot.yaml:13:31: canopen.buses[0].drives[0].valve.spool_full_scale: expected an "
       "integer in [1, 32767]"},
      {edited("            spool_full_scale: 10000\n", ""),
       "canopen.buses[0].drives[0].valve: expected a key 'spool_full_scale'"},
      {edited("hold_spool: -0.02", "hold_spool: 2"), "valve.hold_spool: expected a number in"},
      {edited("[device_control_word, spool_set_point]", "[device_control_word]"),
       "robot.yaml:12:13: canopen.buses[0].drives[0].valve: expected the valve's set point "
       "spool_set_point in an rpdo map, found not mapped"},
      {edited("spool_actual, axis_position_actual", "spool_actual"),
       "drives[0].valve.transducer: expected the transducer position axis_position_actual in a "
       "tpdo map of the valve, found not mapped"},
      {edited("node: 12}", "node: 13}"),
       "drives[1].valve.transducer: expected an encoder node on bus can0, found no node 13"},
      {edited("map: [position_value]", "map: [statusword]"),
       "expected the transducer position position_value in a tpdo map of reach_scale (node 12)"},
      {edited("{counts_per_metre: 100000, zero: 50000}", "{zero: 50000}"),
       "valve.transducer: expected counts_per_metre (a cylinder) or counts_per_rad"},
      {edited("control_mode: spool_closed_loop", "control_mode: axis_position"),
       "expected the transducer on the valve in axis_position mode"},
      {edited("counts_per_metre: 100000,", "counts_per_metre: 100000, countz: 1,"),
       "unknown key 'countz'"},
      {edited("device_type: 0x00010196", "device_type: 0x00010196\n          valve: {}"),
       "drives[2].valve: expected a valve: key on a CiA 408 device only"},
  };
  for (const auto& c : cases) {
    const std::string e = problems_of(c.yaml);
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.expected << "\n--- got:\n" << e;
  }
}

}  // namespace
}  // namespace jointd::config
