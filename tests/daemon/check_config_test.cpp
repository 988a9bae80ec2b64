#include "daemon/check_config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace jointd::daemon {
namespace {

struct Outcome {
  int status;
  std::string out, err;
};

Outcome check(const std::string& file, std::optional<std::string> bus = std::nullopt) {
  std::ostringstream out, err;
  const int s = check_config({file, bus}, out, err);
  return {s, out.str(), err.str()};
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A shipped robot without its own canopen: section, to attach test buses to.
std::string robot_only(const char* name) {
  const std::string text =
      read(std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml");
  return text.substr(0, text.find("\ncanopen:")) + "\n";
}

// Six CSP drives with a 6-byte RPDO (controlword + target) and an 8-byte TPDO each on one
// 1 Mbit/s bus.
std::string canopen_section(int rate_hz) {
  std::string s = "canopen:\n  cycle_rate: " + std::to_string(rate_hz) +
                  "\n  buses:\n    - name: can0\n      uri: loopback://check\n      drives:\n";
  for (int n = 1; n <= 6; ++n)
    s +=
        "        - name: j" + std::to_string(n) + "\n          node: " + std::to_string(n) +
        "\n          mode: csp\n"
        "          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: "
        "1.0}\n"
        "          rpdo:\n            - {number: 1, transmission_type: 1, map: [controlword, target_position]}\n"
        "          tpdo:\n            - {number: 1, transmission_type: 1, map: [statusword, "
        "position_actual, torque_actual]}\n";
  return s;
}

TEST(CheckConfig, ShippedRobotsAreUsable) {
  for (const char* robot : {"puma560", "yg1", "arcwelder5"}) {
    const Outcome o = check(robot);
    EXPECT_EQ(o.status, 0) << robot << "\n" << o.err;
    EXPECT_NE(o.out.find("configuration ok"), std::string::npos);
    EXPECT_NE(o.out.find("can0"), std::string::npos) << robot << ": its bus budget";
  }
  EXPECT_NE(check("yg1").out.find("joint limits the motors guarantee"), std::string::npos);
  EXPECT_NE(check("puma560").out.find("tool limits (Cartesian moves; tool: limits:): speed 0.5 m/s, "
                                      "acceleration 2 m/s^2, jerk 20 m/s^3; turning 85.94 deg/s"),
            std::string::npos)
      << check("puma560").out;
}

TEST(CheckConfig, PrintsTheBusBudgetAndRefusesAnOverloadedBus) {
  const std::string robot = robot_only("puma560");
  const Outcome ok = check(write("check_500.yaml", robot + canopen_section(500)));
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("can0"), std::string::npos) << ok.out;
  const Outcome over = check(write("check_1000.yaml", robot + canopen_section(1000)));
  EXPECT_EQ(over.status, 2);
  EXPECT_NE(over.err.find("can0"), std::string::npos) << over.err;
  EXPECT_NE(over.err.find("refused"), std::string::npos) << over.err;
}

// A CiA 408 valve on the bus that turns no joint (a gripper's): booted with the bus, and its PDOs
// are in the budget like any node's — enough, at 500 Hz, to push six drives' bus over 80 %.
TEST(CheckConfig, TheBudgetCountsAValvesPdos) {
  const auto files = [](int rate) {
    std::string section = canopen_section(rate);
    const std::string loopback = "uri: loopback://check";
    section.replace(section.find(loopback), loopback.size(),
                    "uri: udp://127.0.0.1:15001?local=15000");
    const std::string plain =
        write("valve_free_" + std::to_string(rate) + ".yaml", robot_only("puma560") + section);
    section +=
        "        - name: gripper\n          node: 10\n          device_type: 0x00010198\n"
        "          valve: {control_mode: spool_open_loop, spool_full_scale: 16384,\n"
        "                  transducer: {counts_per_metre: 100000}}\n"
        "          rpdo: [{number: 1, map: [device_control_word, spool_set_point]}]\n"
        "          tpdo: [{number: 1, map: [device_status_word, axis_position_actual]}]\n";
    return std::pair{plain, write("valve_gripper_" + std::to_string(rate) + ".yaml",
                                  robot_only("puma560") + section)};
  };
  const auto load = [](const std::string& out) {  // "total: ... load 45.2 % (ceiling"
    const std::size_t at = out.find(", load ", out.find("  total: "));
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 7));
  };
  const auto [plain250, valve250] = files(250);
  const Outcome with = check(valve250), without = check(plain250);
  ASSERT_EQ(with.status, 0) << with.err;
  ASSERT_EQ(without.status, 0) << without.err;
  EXPECT_NE(with.out.find("node 10 RPDO1"), std::string::npos) << with.out;
  EXPECT_NE(with.out.find("node 10 TPDO1"), std::string::npos) << with.out;
  EXPECT_EQ(without.out.find("node 10"), std::string::npos);
  EXPECT_GT(load(with.out), load(without.out) + 0.5) << with.out;
  const auto [plain500, valve500] = files(500);
  EXPECT_EQ(check(plain500).status, 0);
  const Outcome over = check(valve500);
  EXPECT_EQ(over.status, 2);
  EXPECT_NE(over.err.find("bus can0: worst-case load"), std::string::npos) << over.err;
}

TEST(CheckConfig, BusOverrideIsValidated) {
  const std::string robot = robot_only("puma560");
  const std::string file = write("check_bus.yaml", robot + canopen_section(500));
  EXPECT_EQ(check(file, "udp://127.0.0.1:15001?local=15000").status, 0);
  const Outcome bad = check(file, "tcp://nowhere");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--bus"), std::string::npos);
}

TEST(CheckConfig, JointLimitsBeyondTheMotorsAndBadYamlAreRefused) {
  std::string yg1 = read(std::string(JOINTD_SOURCE_DIR) + "/config/robots/yg1.yaml");
  const std::string from = "velocity: 20 deg, acceleration: 100 deg, jerk: 1000 deg, effort: 300";
  ASSERT_NE(yg1.find(from), std::string::npos);
  yg1.replace(yg1.find(from), from.size(),
              "velocity: 60 deg, acceleration: 100 deg, jerk: 1000 deg, effort: 300");
  const Outcome fast = check(write("check_yg1_fast.yaml", yg1));
  EXPECT_EQ(fast.status, 2);
  EXPECT_NE(fast.err.find("lower_arm: velocity limit"), std::string::npos) << fast.err;
  const Outcome broken = check(write("check_broken.yaml", "name: x\njoints: 3\n"));
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.err.find("joints"), std::string::npos);
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// --check-config runs the controller's own checks too, so the service's ExecStartPre catches
// what would stop jointd (a typo in safety:, a drive bound to no motor).
TEST(CheckConfig, AlsoChecksTheControllerSections) {
  std::ostringstream out, err;
  CheckConfigOptions o;
  o.config_file = "puma560";
  EXPECT_EQ(check_config(o, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("following error limit"), std::string::npos) << out.str();
  const std::string text =
      read(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml") +
      "safety:\n  velocity_marg: 0.3\n";
  o.config_file = write("check_safety_typo.yaml", text);
  std::ostringstream out2, err2;
  EXPECT_EQ(check_config(o, out2, err2), 2);
  EXPECT_NE(err2.str().find("safety.velocity_marg"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace jointd::daemon
