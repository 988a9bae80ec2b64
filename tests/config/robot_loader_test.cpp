#include "config/robot_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace jointd::config {
namespace {

const char* kGood = R"(name: two
gravity: [0, 0, -9.81]
joints:
  - name: a
    alpha: 0 deg
    a: 0
    limits: {min: -90 deg, max: 90 deg, velocity: 1, acceleration: 2, jerk: 3, effort: 4}
    link: {mass: 2, com: [0.1, 0, 0], box: {x: 0.2, y: 0.05, z: 0.05}}
  - name: b
    type: prismatic
    alpha: -90 deg
    a: 0.3
    limits: {min: 0, max: 0.5, velocity: 1, acceleration: 2, jerk: 3, effort: 40}
    link: {mass: 1, inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01, ixy: 0.001}}
tool: {xyz: [0, 0, 0.1], rpy: [0, 90 deg, 0]}
)";

std::vector<Problem> problems_of(const std::string& text) {
  try {
    load_robot_model_from_string(text, "r.yaml");
  } catch (const ConfigError& e) {
    return e.problems();
  }
  return {};
}

bool has(const std::vector<Problem>& ps, const std::string& path, const std::string& expected_part,
         int line = 0) {
  for (const Problem& p : ps)
    if (p.path == path && p.expected.find(expected_part) != std::string::npos &&
        (line == 0 || p.line == line))
      return true;
  return false;
}

// Replaces the first occurrence of `from` (which must be there) with `to`.
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string dump(const std::vector<Problem>& ps) {
  std::string s;
  for (const Problem& p : ps) s += p.str() + "\n";
  return s;
}

TEST(RobotLoader, ReadsAGoodDescription) {
  const kin::Model m = load_robot_model_from_string(kGood, "r.yaml");
  ASSERT_EQ(m.nq, 2);
  EXPECT_EQ(m.joints[1].type, kin::JointType::kPrismatic);
  EXPECT_NEAR(m.joints[0].limits.position_max, M_PI / 2, 1e-15);
  EXPECT_NEAR(m.joints[0].link.inertia(0, 0), 2.0 / 12 * (0.05 * 0.05 + 0.05 * 0.05), 1e-15);
  EXPECT_DOUBLE_EQ(m.joints[1].link.inertia(0, 1), -0.001);  // (3-38): −I_xy off the diagonal
  EXPECT_NEAR(m.tool.R(0, 2), 1.0, 1e-15);                   // pitch 90°: z_tool along x
  EXPECT_EQ(m.joints[1].sin_alpha, -1.0);
}

TEST(RobotLoader, ToolLimitsAreReadWithUnitsAndChecked) {
  const kin::Model d = load_robot_model_from_string(kGood, "r.yaml");
  EXPECT_DOUBLE_EQ(d.tool_limits.speed, kin::ToolLimits{}.speed);  // none given: the defaults
  const std::string with = edit(kGood, "rpy: [0, 90 deg, 0]}",
                                "rpy: [0, 90 deg, 0], limits: {speed: 0.25, jerk: 5, "
                                "angular_speed: 90 deg}}");
  const kin::Model m = load_robot_model_from_string(with, "r.yaml");
  EXPECT_DOUBLE_EQ(m.tool_limits.speed, 0.25);
  EXPECT_DOUBLE_EQ(m.tool_limits.jerk, 5.0);
  EXPECT_NEAR(m.tool_limits.angular_speed, M_PI / 2, 1e-15);
  EXPECT_DOUBLE_EQ(m.tool_limits.acceleration, kin::ToolLimits{}.acceleration);
  EXPECT_NEAR(m.tool.R(0, 2), 1.0, 1e-15);  // the pose is still read beside the limits
  const auto negative = problems_of(edit(with, "speed: 0.25", "speed: -1"));
  EXPECT_TRUE(has(negative, "tool.limits.speed", "a positive limit")) << dump(negative);
  const auto unknown = problems_of(edit(with, "jerk: 5", "jerks: 5"));
  EXPECT_FALSE(unknown.empty());
  EXPECT_NE(dump(unknown).find("tool.limits.jerks"), std::string::npos) << dump(unknown);
  const auto word = problems_of(edit(with, "speed: 0.25", "speed: fast"));
  EXPECT_TRUE(has(word, "tool.limits.speed", "number")) << dump(word);
}

// What each shipped file says, as read (values copied from the files: a loader that drops or
// mis-converts a key fails here, not only one that throws).
struct Shipped {
  const char* file;
  int nq;
  std::vector<std::string> joints;
  kin::JointType first_type;
  double first_max, first_velocity;  // rad or m, rad/s or m/s
  double tool_z;
  std::size_t coupled;
  double link2_mass;  // joint 2's link (index 1)
};

TEST(RobotLoader, ShippedRobotsSayWhatTheirFilesSay) {
  constexpr double kDeg = M_PI / 180.0;
  const std::vector<std::string> puma = {"j1", "j2", "j3", "j4", "j5", "j6"};
  const std::vector<std::string> welder = {"waist", "lower_arm", "upper_arm", "wrist_bend",
                                           "tool_roll"};
  const Shipped shipped[] = {
      {"puma560", 6, puma, kin::JointType::kRevolute, 160 * kDeg, 2.5, 0.0, 0, 17.4},
      {"puma560_1khz", 6, puma, kin::JointType::kRevolute, 160 * kDeg, 2.5, 0.0, 0, 17.4},
      {"yg1", 5, welder, kin::JointType::kRevolute, 135 * kDeg, 90 * kDeg, 0.15, 2, -1},
      {"arcwelder5", 5, welder, kin::JointType::kRevolute, 135 * kDeg, 90 * kDeg, 0.0, 0, -1},
      {"hydraulic2", 2, {"lift", "reach"}, kin::JointType::kPrismatic, 0.25, 0.4, 0.2, 0, -1},
      {"mixed3", 3, {"lift", "reach", "wrist"}, kin::JointType::kPrismatic, 0.25, 0.4, 0.15, 0, -1},
  };
  for (const Shipped& e : shipped) {
    SCOPED_TRACE(e.file);
    const std::string path = resolve_robot_path(e.file);
    EXPECT_NE(path.find("config/robots"), std::string::npos) << path;
    const kin::Model m = load_robot_model(path);
    EXPECT_EQ(m.name, e.file);
    ASSERT_EQ(m.nq, e.nq);
    for (int j = 0; j < m.nq; ++j)
      EXPECT_EQ(m.joints[static_cast<std::size_t>(j)].name, e.joints[static_cast<std::size_t>(j)]);
    EXPECT_EQ(m.joints[0].type, e.first_type);
    EXPECT_NEAR(m.joints[0].limits.position_max, e.first_max, 1e-12);
    EXPECT_NEAR(m.joints[0].limits.position_min, -e.first_max, 1e-12);
    EXPECT_NEAR(m.joints[0].limits.velocity, e.first_velocity, 1e-12);
    EXPECT_NEAR(m.tool.p.z(), e.tool_z, 1e-12);
    EXPECT_EQ(m.coupled_limits.size(), e.coupled);
    if (e.link2_mass >= 0) {
      EXPECT_NEAR(m.joints[1].link.mass, e.link2_mass, 1e-12);
    }
  }
  // The PUMA's published DH lengths (Craig's convention, as the file writes them).
  const kin::Model p = load_robot_model(resolve_robot_path("puma560"));
  EXPECT_NEAR(p.joints[2].dh.a, 0.4318, 1e-12);
  EXPECT_NEAR(p.joints[2].dh.d, 0.15005, 1e-12);
  EXPECT_NEAR(p.joints[1].dh.alpha, -M_PI / 2, 1e-12);
  EXPECT_NEAR(p.tool_limits.speed, 0.5, 1e-12);
  // YG-1's coupled limit θ2 + θ3 in [−20°, 40°], and its tool pitched 30°.
  const kin::Model y = load_robot_model(resolve_robot_path("yg1"));
  EXPECT_EQ(y.coupled_limits[0].name, "upper_arm_to_horizontal");
  EXPECT_NEAR(y.coupled_limits[0].min, -20 * kDeg, 1e-12);
  EXPECT_NEAR(y.coupled_limits[0].max, 40 * kDeg, 1e-12);
  EXPECT_NEAR(std::atan2(y.tool.R(0, 2), y.tool.R(2, 2)), 30 * kDeg, 1e-12);
}

TEST(RobotLoader, ReportsEveryProblemWithLineAndPath) {
  std::string bad = kGood;
  bad = edit(bad, "velocity: 1, acceleration: 2, jerk: 3, effort: 4",
             "velocity: -1, acceleration: 2, jerk: .nan, effort: 4");
  bad = edit(bad, "min: 0, max: 0.5", "min: 0.6, max: 0.5");
  bad = edit(bad, "ixy: 0.001", "ixy: 0.02");  // not positive definite
  bad = edit(bad, "    alpha: -90 deg", "    alpah: -90 deg");
  bad += "gravty: [0, 0, -9.81]\n";
  const auto ps = problems_of(bad);
  EXPECT_TRUE(has(ps, "joints[0].limits.velocity", "positive", 7)) << dump(ps);
  EXPECT_TRUE(has(ps, "joints[0].limits.jerk", "angle", 7)) << dump(ps);
  EXPECT_TRUE(has(ps, "joints[1].limits.max", "max >= min", 13)) << dump(ps);
  EXPECT_TRUE(has(ps, "joints[1].link", "positive principal moments")) << dump(ps);
  EXPECT_TRUE(has(ps, "joints[1].alpah", "did you mean 'alpha'", 11)) << dump(ps);
  EXPECT_TRUE(has(ps, "joints[1]", "a key 'alpha'")) << dump(ps);
  EXPECT_TRUE(has(ps, "gravty", "did you mean 'gravity'")) << dump(ps);
  EXPECT_GE(ps.size(), 7u);
  for (const Problem& p : ps) EXPECT_EQ(p.file, "r.yaml");
}

TEST(RobotLoader, MassRulesAndTheTriangleInequality) {
  std::string zero_mass = kGood;
  zero_mass = edit(zero_mass, "mass: 2,", "mass: 0,");
  EXPECT_TRUE(has(problems_of(zero_mass), "joints[0].link.mass", "positive mass"));
  std::string negative = kGood;
  negative = edit(negative, "mass: 2,", "mass: -2,");
  EXPECT_TRUE(has(problems_of(negative), "joints[0].link.mass", ">= 0"));
  std::string triangle = kGood;
  triangle = edit(triangle, "{ixx: 0.01, iyy: 0.01, izz: 0.01, ixy: 0.001}",
                  "{ixx: 0.01, iyy: 0.01, izz: 0.05}");
  EXPECT_TRUE(has(problems_of(triangle), "joints[1].link", "triangle inequality"));
  // A stated reason accepts published data that violates only the triangle inequality.
  std::string excused = triangle;
  excused = edit(excused, "izz: 0.05}", "izz: 0.05}, nonphysical_inertia_ok: \"as published\"");
  EXPECT_TRUE(problems_of(excused).empty()) << dump(problems_of(excused));
}

TEST(RobotLoader, SyntaxErrorsAndWrongShapes) {
  auto ps = problems_of("name: [x\njoints: 3\n");
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].expected, "valid YAML");
  EXPECT_GT(ps[0].line, 0);
  ps = problems_of("name: x\njoints: 3\n");
  EXPECT_TRUE(has(ps, "joints", "a sequence")) << dump(ps);
  ps = problems_of("- 1\n- 2\n");
  EXPECT_TRUE(has(ps, "", "a map")) << dump(ps);
  std::string nine = "name: x\njoints:\n";
  for (int i = 0; i < 9; ++i)
    nine += "  - {name: j" + std::to_string(i) +
            ", alpha: 0, a: 0, limits: {min: -1, max: 1, velocity: 1, acceleration: 1, jerk: 1, "
            "effort: 1}}\n";
  EXPECT_TRUE(has(problems_of(nine), "joints", "between 1 and 8 joints"));
}

TEST(RobotLoader, CoupledLimitsAndBalancer) {
  std::string t = kGood;
  t += "coupled_limits:\n  - {name: sum, coefficients: [1, 1], min: -10 deg, max: 20 deg}\n";
  t += "balancer: {joint: a, stiffness: 1000, free_length: 0.2, h1: 0.2, h2: 0.05, l2: 0.3}\n";
  const kin::Model m = load_robot_model_from_string(t, "r.yaml");
  ASSERT_EQ(m.coupled_limits.size(), 1u);
  EXPECT_NEAR(m.coupled_limits[0].max, 20 * M_PI / 180, 1e-15);
  ASSERT_TRUE(m.balancer.has_value());
  EXPECT_EQ(m.balancer->joint, 0);
  std::string bad = kGood;
  bad += "coupled_limits:\n  - {name: sum, coefficients: [1, 1, 1], min: 0, max: 1}\n";
  bad += "balancer: {joint: zz, stiffness: 1000, free_length: 0.2, h1: 0.2, h2: 0.05, l2: 0.3}\n";
  const auto ps = problems_of(bad);
  EXPECT_TRUE(has(ps, "coupled_limits[0].coefficients", "2 numbers")) << dump(ps);
  EXPECT_TRUE(has(ps, "balancer.joint", "name of a joint")) << dump(ps);
}

}  // namespace
}  // namespace jointd::config
