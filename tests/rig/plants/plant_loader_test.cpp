#include "rig/plants/plant_loader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "config/robot_loader.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace jointd::rig {
namespace {

std::string robot_file(const std::string& name) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

TEST(PlantConfig, EveryShippedRobotHasPlantsForEveryJoint) {
  for (const char* name : {"puma560", "yg1", "arcwelder5", "hydraulic2"}) {
    kin::Model model;
    const PlantConfig c = load_plant_config(robot_file(name), &model);
    EXPECT_EQ(c.axes.size(), model.joints.size()) << name;
    for (std::size_t k = 0; k < c.axes.size(); ++k)
      EXPECT_EQ(c.axes[k].joint, model.joints[k].name);
  }
}

TEST(PlantConfig, ArcWelderWaistIsTheBooks) {
  const PlantConfig c = load_plant_config(robot_file("arcwelder5"));
  const AxisPlantConfig& w = c.axes[0];
  ASSERT_EQ(w.kind, PlantKind::kElectric);
  const DcMotorParams& m = w.electric.motor;
  ASSERT_TRUE(w.position_gain.has_value());
  EXPECT_NEAR(*w.position_gain * m.torque_constant / m.resistance, 50.0, 0.05);  // K_m
  EXPECT_NEAR(m.viscous_friction + m.torque_constant * m.back_emf_constant / m.resistance, 0.142,
              1e-3);  // C_m
  EXPECT_DOUBLE_EQ(m.rotor_inertia, 5.56e-3);
  EXPECT_DOUBLE_EQ(w.electric.flexspline.stiffness, 1.27e6);
  EXPECT_DOUBLE_EQ(w.electric.flexspline.damping, 76.2);
  EXPECT_DOUBLE_EQ(w.electric.flexspline.ratio, 100.0);
  EXPECT_EQ(w.electric.encoder.counts_per_rev, 8192);
}

TEST(PlantConfig, HydraulicArmLoadsAsARobotAndMovesAlongItsAxes) {
  const kin::Model m = config::load_robot_model(robot_file("hydraulic2"));
  ASSERT_EQ(m.nq, 2);
  EXPECT_EQ(m.joints[0].type, kin::JointType::kPrismatic);
  EXPECT_EQ(m.joints[1].type, kin::JointType::kPrismatic);
  kin::Data d(m);
  VectorJ q = VectorJ::Zero(2);
  const Eigen::Vector3d p0 = kin::tool_pose(m, d, q).p;
  EXPECT_NEAR((p0 - Eigen::Vector3d(1.0, 0.0, 1.0)).norm(), 0.0, 1e-12);
  q << 0.1, 0.0;
  EXPECT_NEAR((kin::tool_pose(m, d, q).p - p0 - Eigen::Vector3d(0, 0, 0.1)).norm(), 0.0, 1e-12);
  q << 0.0, 0.1;
  EXPECT_NEAR((kin::tool_pose(m, d, q).p - p0 - Eigen::Vector3d(0.1, 0, 0)).norm(), 0.0, 1e-12);
  const PlantConfig c = load_plant_config(robot_file("hydraulic2"));
  ASSERT_EQ(c.axes[0].kind, PlantKind::kHydraulic);
  EXPECT_DOUBLE_EQ(c.axes[0].hydraulic.piston_area, 3.1e-3);
  EXPECT_EQ(c.axes[0].counts_per_metre, 100000);  // the piston's linear scale
  EXPECT_EQ(c.axes[0].encoder.counts_per_rev, 0) << "no revolutions on a cylinder";
  // The stroke covers the joint's range.
  EXPECT_GE(0.5 * c.axes[0].hydraulic.stroke, m.joints[0].limits.position_max);
  EXPECT_GE(0.5 * c.axes[1].hydraulic.stroke, m.joints[1].limits.position_max);
}

const char* kBase = R"(name: t
joints:
  - {name: a, alpha: 0, a: 0, d: 0, limits: {min: -1, max: 1, velocity: 1, acceleration: 1, jerk: 1, effort: 1}, link: {mass: 1, inertia: [1, 1, 1]}}
drives:
  nodes: [1]        # someone else's key: left alone
  plants:
    axes:
)";

std::string with_axis(const std::string& axis) {
  return std::string(kBase) + axis;
}

const char* kMotor =
    "        motor: {resistance: 1, inductance: 0.001, torque_constant: 0.1, back_emf_constant: "
    "0.1,\n"
    "                rotor_inertia: 1e-4, current_limit: 5, voltage_limit: 48}\n";

std::string error_of(const std::string& text) {
  try {
    load_plant_config_from_string(text, "test.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PlantConfig, ReadsAMinimalElectricAxis) {
  const PlantConfig c = load_plant_config_from_string(
      with_axis(std::string("      - joint: a\n") + kMotor +
                "        flexspline: {stiffness: 1e4, damping: 1, ratio: -50}\n"),
      "t.yaml");
  ASSERT_EQ(c.axes.size(), 1u);
  EXPECT_DOUBLE_EQ(c.axes[0].electric.flexspline.ratio, -50.0);
  EXPECT_DOUBLE_EQ(c.substep, 2.5e-4);
  ArmPlant plant(config::load_robot_model_from_string(with_axis(""), "t.yaml"));
  (void)plant;
}

TEST(PlantConfig, ReportsBadInputWithItsPlace) {
  // Wrong joint name.
  std::string e =
      error_of(with_axis(std::string("      - joint: b\n") + kMotor +
                         "        flexspline: {stiffness: 1e4, damping: 1, ratio: 5}\n"));
  EXPECT_NE(e.find("drives.plants.axes[0].joint"), std::string::npos) << e;
  EXPECT_NE(e.find("(a)"), std::string::npos) << e;
  // Zero ratio, negative stiffness.
  e = error_of(with_axis(std::string("      - joint: a\n") + kMotor +
                         "        flexspline: {stiffness: -1, damping: 1, ratio: 0}\n"));
  EXPECT_NE(e.find("ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("stiffness"), std::string::npos) << e;
  // Neither motor nor hydraulic.
  e = error_of(with_axis("      - joint: a\n"));
  EXPECT_NE(e.find("exactly one of"), std::string::npos) << e;
  // A hydraulic cylinder on a revolute joint.
  e =
      error_of(with_axis("      - joint: a\n        hydraulic: {supply_pressure: 1e7, "
                         "valve_coefficient: 1e-4, spool_max: 1e-3,\n"
                         "          bulk_modulus: 1e9, piston_area: 1e-3, stroke: 0.3, "
                         "dead_volume: 1e-4, mass: 10}\n"));
  EXPECT_NE(e.find("prismatic"), std::string::npos) << e;
  // A typo gets a hint.
  e = error_of(with_axis(std::string("      - joint: a\n") + kMotor +
                         "        flexspline: {stifness: 1e4, damping: 1, ratio: 5}\n"));
  EXPECT_NE(e.find("stiffness"), std::string::npos) << e;
  EXPECT_NE(e.find("stifness"), std::string::npos) << e;
  // Counts per metre on the piston, counts per revolution on a motor: the other kind's key is
  // refused naming the right one (hydraulic2.yaml once said counts_per_rev for counts per metre).
  const std::string piston =
      "      - joint: a\n        hydraulic: {supply_pressure: 1e7, valve_coefficient: 1e-4, "
      "spool_max: 1e-3,\n          bulk_modulus: 1e9, piston_area: 1e-3, stroke: 0.3, "
      "dead_volume: 1e-4, mass: 10}\n";
  e = error_of(with_axis(piston + "        encoder: {counts_per_rev: 100000}\n"));
  EXPECT_NE(e.find("drives.plants.axes[0].encoder.counts_per_rev: expected 'counts_per_metre' (a "
                   "hydraulic axis' encoder is a linear scale on the piston: counts per metre), "
                   "found 'counts_per_rev'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("test.yaml:11:"), std::string::npos) << "file:line of the old key\n" << e;
  e = error_of(with_axis(std::string("      - joint: a\n") + kMotor +
                         "        flexspline: {stiffness: 1e4, damping: 1, ratio: 5}\n"
                         "        encoder: {counts_per_metre: 4096}\n"));
  EXPECT_NE(e.find("drives.plants.axes[0].encoder.counts_per_metre: expected 'counts_per_rev'"),
            std::string::npos)
      << e;
  // Missing section.
  e = error_of(
      "name: t\njoints:\n  - {name: a, alpha: 0, a: 0, d: 0, limits: {min: -1, max: 1, velocity: "
      "1, acceleration: 1, jerk: 1, effort: 1}, link: {mass: 1, inertia: [1, 1, 1]}}\n");
  EXPECT_NE(e.find("drives: plants:"), std::string::npos) << e;
  // Axis count.
  e = error_of(std::string(kBase) + "      []\n");
  EXPECT_FALSE(e.empty());
}

}  // namespace
}  // namespace jointd::rig
