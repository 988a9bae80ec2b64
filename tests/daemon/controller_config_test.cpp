#include "controller_config/controller_config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "config/diagnostics.hpp"

namespace jointd::daemon {
namespace {

std::string shipped(const std::string& name) {
  std::ifstream in(std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes text to a file of this test's own and loads it; returns the error text ("" if none).
std::string load_error(const std::string& text, ControllerConfig* out = nullptr) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/cc-" + info->name() + ".yaml";
  std::ofstream(path) << text;
  try {
    ControllerConfig c = load_controller_config(path);
    if (out) *out = std::move(c);
    return "";
  } catch (const config::ConfigError& e) {
    return e.what();
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(ControllerConfig, ShippedArmsBindEveryMotorToItsDrive) {
  const ControllerConfig p = load_controller_config("puma560");
  ASSERT_EQ(p.drives.size(), 6u);
  for (std::size_t m = 0; m < 6; ++m) {
    EXPECT_EQ(p.canopen.buses[p.drives[m].bus].nodes[p.drives[m].node].id, m + 1);
    EXPECT_EQ(p.mode[m], control::servo::AxisMode::kPosition);
    EXPECT_FALSE(p.drives[m].has_velocity);  // TPDO1 has statusword, position, torque
  }
  EXPECT_DOUBLE_EQ(p.period, 1.0 / 250);
  EXPECT_DOUBLE_EQ(p.supervisor.following_error[0], 0.1);
  const ControllerConfig y = load_controller_config("yg1");
  ASSERT_EQ(y.drives.size(), 5u);
  EXPECT_EQ(y.supervisor.coupled_count, 2);
  EXPECT_EQ(y.canopen.buses[0].nodes[y.drives[2].node].name, "upper_arm");
}

TEST(ControllerConfig, ReadsTheControllerAndSafetySections) {
  ControllerConfig c;
  const std::string text =
      replace(replace(shipped("puma560"), "          mode: csp\n", "          mode: csv\n"),
              "map: [controlword, target_position, torque_offset]",
              "map: [controlword, target_velocity, torque_offset]") +
      "controller:\n  feedforward: 0.5\n  enable_timeout: 3\n  pid:\n"
      "    j1: {Pgain: 30, FF1: 1, maxoutput: 12}\n"
      "safety:\n  following_error: [0.05, 0.06, 0.07, 0.2, 0.2, 0.2]\n"
      "  velocity_margin: 0.1\n  max_consecutive_overruns: 4\n";
  ASSERT_EQ(load_error(text, &c), "");
  EXPECT_EQ(c.mode[0], control::servo::AxisMode::kVelocity);
  EXPECT_EQ(c.pid[0].pgain, 30);
  EXPECT_EQ(c.pid[0].maxoutput, 12);
  EXPECT_EQ(c.feedforward, 0.5);
  EXPECT_EQ(c.enable_timeout, 3);
  EXPECT_EQ(c.supervisor.following_error[2], 0.07);
  EXPECT_EQ(c.supervisor.velocity_margin, 0.1);
  EXPECT_EQ(c.supervisor.max_consecutive_overruns, 4);
}

TEST(ControllerConfig, SaysWhatIsWrongAndWhere) {
  const std::string base = shipped("puma560");
  std::string e = load_error(base + "safety:\n  following_eror: 0.1\n");
  EXPECT_NE(e.find("safety.following_eror"), std::string::npos) << e;
  EXPECT_NE(e.find("following_error"), std::string::npos) << e;
  e = load_error(base + "safety:\n  following_error: [0.1, 0.1]\n");
  EXPECT_NE(e.find("safety.following_error"), std::string::npos) << e;
  e = load_error(base + "controller:\n  pid:\n    j9: {Pgain: 1}\n");
  EXPECT_NE(e.find("controller.pid.j9"), std::string::npos) << e;
  EXPECT_NE(e.find("the name of a drive"), std::string::npos) << e;
  // Gains on a csp drive would do nothing (the drive closes the loop): refused where they are.
  e = load_error(base + "controller:\n  pid:\n    j2: {Pgain: 30}\n");
  EXPECT_NE(e.find("controller.pid.j2"), std::string::npos) << e;
  EXPECT_NE(e.find("PID gains only for csv or cst drives"), std::string::npos) << e;
  EXPECT_NE(e.find("drive j2 in mode csp"), std::string::npos) << e;
  e = load_error(base + "controller:\n  feedforward: 2\n");
  EXPECT_NE(e.find("controller.feedforward"), std::string::npos) << e;
  e = load_error(replace(base, "        - name: j3\n", "        - name: bogus\n"));
  EXPECT_NE(e.find("the name of a motor or joint of puma560"), std::string::npos) << e;
  EXPECT_NE(e.find("none for motor 3"), std::string::npos) << e;
  e = load_error(replace(base, "          mode: csp\n", "          mode: cst\n"));
  EXPECT_NE(e.find("gains for a cst drive"), std::string::npos) << e;
  EXPECT_NE(e.find("a mapping with target_torque"), std::string::npos) << e;
  e = load_error(replace(base, "map: [statusword, position_actual, torque_actual]",
                         "map: [statusword, torque_actual]"));
  EXPECT_NE(e.find("a mapping with position_actual"), std::string::npos) << e;
}

TEST(ControllerConfig, BusOverrideAndMissingCanopen) {
  const ControllerConfig c = load_controller_config("puma560", std::string("loopback://x"));
  EXPECT_EQ(c.canopen.buses[0].uri, "loopback://x");
  EXPECT_THROW(load_controller_config("puma560", std::string("tcp://nowhere")),
               config::ConfigError);
  std::string text = shipped("puma560");
  text = text.substr(0, text.find("canopen:"));
  const std::string e = load_error(text);
  EXPECT_NE(e.find("a canopen: section"), std::string::npos) << e;
}

}  // namespace
}  // namespace jointd::daemon
