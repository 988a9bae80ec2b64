// jointctl transmission, called in process: JSON Lines in → JSON Lines out (interfaces.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "config/diagnostics.hpp"
#include "controller_config/units_table.hpp"
#include "tests/tools/command_runner.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"

namespace jointd::tools {
namespace {

using Output = test::CommandOutput;
using test::numbers;

Output run(const std::string& robot, const std::string& input) {
  return test::run_command(run_transmission, {"--robot", robot}, input);
}

TEST(TransmissionCommand, JointToMotorAndBackOnYg1) {
  const Output a =
      run("yg1",
          "{\"joint\": [0.1, 0.2, 0.1, -0.3, 0.5], \"joint_velocity\": [0, 0.1, 0, 0, 0],"
          " \"motor_effort\": [0, 1, 0, 0, 0]}\n");
  ASSERT_EQ(a.code, 0) << a.raw;
  ASSERT_EQ(a.lines.size(), 1u);
  const json::Value& o = a.lines[0];
  ASSERT_TRUE(o.contains("motor")) << a.raw;
  ASSERT_TRUE(o.contains("motor_velocity"));
  ASSERT_TRUE(o.contains("joint_effort"));
  ASSERT_TRUE(o.contains("jacobian"));
  EXPECT_EQ(o.at("jacobian").size(), 5u);
  const std::vector<double> motor = numbers(o.at("motor"));
  const std::vector<double> mv = numbers(o.at("motor_velocity"));
  // Only the lower arm moves; its screw and, through θ'3 = θ2 + θ3, the upper-arm screw turn.
  EXPECT_NE(mv[1], 0.0);
  EXPECT_NE(mv[2], 0.0);
  EXPECT_EQ(mv[0], 0.0);

  std::string back = "{\"motor\": [";
  for (std::size_t i = 0; i < motor.size(); ++i) {
    if (i) back += ",";
    back += json::dump(motor[i]);
  }
  back += "]}\n";
  const Output b = run("yg1", back);
  ASSERT_EQ(b.code, 0) << b.raw;
  const std::vector<double> q = numbers(b.lines[0].at("joint"));
  const double expect[] = {0.1, 0.2, 0.1, -0.3, 0.5};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(q[static_cast<std::size_t>(i)], expect[i], 1e-12);
}

TEST(TransmissionCommand, BadLinesReportAndTheBatchContinues) {
  const Output r = run("yg1",
                       "{\"motor\": [0, 100000, 0, 0, 0]}\n"
                       "{\"joint\": [0, 2.5, 0, 0, 0]}\n"
                       "{\"motor\": [0, 0, 0, 0, 0], \"joint\": [0, 0, 0, 0, 0]}\n"
                       "{\"motor\": [0, 0, 0, 0]}\n"
                       "{\"motor\": [0, 0, 0, 0, 0], \"motor_effort\": [0, 0, 0, 0, 0]}\n"
                       "{\"motor\": [0, 0, 0, 0, 0], \"joint_effort\": [1, 1, 1, 1, 1]}\n");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 6u) << r.raw;
  auto error = [&](std::size_t i) {
    const json::Value* e = json::find(r.lines[i], "error");
    return e ? e->get<std::string>() : std::string();
  };
  EXPECT_NE(error(0).find("line 1: key 'motor': motor 2 (L) reading 1e+05 is outside"), std::string::npos)
      << error(0);
  EXPECT_NE(error(0).find("ball-screw linkage (fig. 2-19)'s valid range (out_of_range)"),
            std::string::npos)
      << error(0);
  EXPECT_NE(error(1).find("line 2: key 'joint': drive angle"), std::string::npos) << error(1);
  EXPECT_NE(error(2).find("either 'motor' or 'joint', not both"), std::string::npos) << error(2);
  EXPECT_NE(error(3).find("key 'motor'"), std::string::npos) << error(3);
  EXPECT_NE(error(4).find("'motor_effort' belongs with 'joint'"), std::string::npos) << error(4);
  EXPECT_EQ(error(5), "");
  ASSERT_TRUE(r.lines[5].contains("motor_effort"));
}

TEST(TransmissionCommand, LimitsReport) {
  cli::Args args(std::vector<std::string>{"--robot", "yg1", "--limits"});
  std::istringstream in("this is not read\n");
  std::ostringstream out, err;
  ASSERT_EQ(run_transmission(args, in, out, err), 0);
  const std::optional<json::Value> v = json::parse(out.str(), nullptr);
  ASSERT_TRUE(v) << out.str();
  const json::Value& motors = v->at("motors");
  ASSERT_EQ(motors.size(), 5u);
  // Waist: 1:100 harmonic drive, 90°/s at the joint → 100 · π/2 rad/s at the motor.
  EXPECT_NEAR(motors[0].at("required_velocity").get<double>(), 50 * M_PI, 1e-9);
  EXPECT_EQ(motors[1].at("element").get<std::string>(), "ball-screw linkage (fig. 2-19)");
  const json::Value& joints = v->at("joints_from_motor_limits");
  ASSERT_EQ(joints.size(), 5u);
  // Waist alone: motor 314 rad/s through 1:100.
  EXPECT_NEAR(joints[0].at("velocity_alone").get<double>(), 3.14, 1e-12);
}

// --units prints the table --check-config prints (daemon/units_table), from the same loader.
TEST(TransmissionCommand, UnitsTableIsTheCheckConfigOne) {
  cli::Args args(std::vector<std::string>{"--robot", "puma560", "--units"});
  std::istringstream in("this is not read\n");
  std::ostringstream out, err;
  ASSERT_EQ(run_transmission(args, in, out, err), 0) << err.str();
  std::ostringstream table;
  daemon::print_units_table(table, daemon::joint_units(daemon::load_controller_config("puma560")));
  EXPECT_EQ(out.str(), table.str());
  EXPECT_NE(out.str().find("negative (-62.611 rad/rad)"), std::string::npos) << out.str();
  cli::Args both(std::vector<std::string>{"--robot", "puma560", "--units", "--limits"});
  EXPECT_THROW(run_transmission(both, in, out, err), cli::UsageError);
}

TEST(TransmissionCommand, RobotWithoutTransmissionIsAUsageError) {
  const std::string file = std::string(JOINTD_BINARY_DIR) + "/no_transmission_robot.yaml";
  {
    std::ofstream f(file);
    f << "name: one\njoints:\n  - name: j1\n    alpha: 0\n    a: 0\n    d: 0\n"
         "    limits: {min: -1, max: 1, velocity: 1, acceleration: 1, jerk: 1, effort: 1}\n";
  }
  cli::Args args(std::vector<std::string>{"--robot", file});
  std::istringstream in;
  std::ostringstream out, err;
  EXPECT_THROW(run_transmission(args, in, out, err), std::runtime_error);
}

}  // namespace
}  // namespace jointd::tools
