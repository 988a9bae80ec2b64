#include "config/transmission_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace jointd::config {
namespace {

namespace tr = jointd::transmission;

kin::Model model(int n) {
  kin::Model m;
  m.nq = n;
  m.joints.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::string name = "j";  // (not "j" + …: GCC 12's -Wrestrict false positive at -O3)
    name += std::to_string(i + 1);
    m.joints[static_cast<std::size_t>(i)].name = name;
    m.joints[static_cast<std::size_t>(i)].limits = {-0.5, 0.5, 1.0, 5.0, 50.0, 100.0};
  }
  return m;
}

struct Loaded {
  std::optional<tr::Transmission> t;
  std::string errors;  // every problem, one per line
};

Loaded read(const std::string& yaml, const kin::Model& m) {
  Diagnostics d("robot.yaml");
  std::optional<YAML::Node> root = parse_yaml_string(yaml, d);
  Loaded out;
  if (root) out.t = read_transmission(YamlNode((*root)["transmission"], "transmission", &d), m);
  try {
    d.throw_if_any();
  } catch (const ConfigError& e) {
    out.errors = e.what();
  }
  return out;
}

const std::string kReducer = "      element: {type: reducer, ratio: 100}\n";
const std::string kEncoder = "    - encoder: {type: absolute, counts_per_rev: 8192}\n";

// A lower-arm screw of the book's fig. 2-19 whose included angle is γ = q + 90°.
std::string screw_motor(const std::string& stroke = "[0.33, 0.66]") {
  return kEncoder +
         "      element:\n"
         "        type: linkage\n"
         "        actuator: ball_screw\n"
         "        lead: 0.005\n"
         "        geometry: fig_2_19\n"
         "        BC: 0.25\n"
         "        BD: 0.45\n"
         "        AB: 0.30\n"
         "        AC: 0.0\n"
         "        Omega: 90 deg\n"
         "        s0: 0.515\n"
         "        stroke: " +
         stroke + "\n";
}

TEST(TransmissionLoader, ReadsReducersLinkagesAndCouplings) {
  const std::string yaml =
      "transmission:\n  motors:\n" + screw_motor() + kEncoder +
      "      element:\n"
      "        type: reducer\n"
      "        stages:\n"
      "          - harmonic_drive: {flexspline_teeth: 200, circular_spline_teeth: 202}\n"
      "          - gear_pair: {driving_teeth: 20, driven_teeth: 40}\n"
      "          - rv: {z1: 10, z2: 30, z3: 39, z4: 40}\n"
      "          - belt: {driving_teeth: 20, driven_teeth: 20}\n"
      "        direction: -1\n"
      "        offset: 10 deg\n" +
      "    - encoder: {type: incremental, counts_per_rev: 4000, direction: -1, "
      "home_position: 0.5}\n"
      "      limits: {velocity: 300, torque: 2}\n" +
      kReducer +
      "  coupling:\n"
      "    - {type: bevel_differential, joints: [j2, 3], za: 20, zb: 30}\n"
      "  q0: [0, 0.1, 5 deg]\n";
  const Loaded l = read(yaml, model(3));
  ASSERT_TRUE(l.t) << l.errors;
  EXPECT_TRUE(l.errors.empty()) << l.errors;
  const tr::Transmission& t = *l.t;
  EXPECT_EQ(t.elements[0].kind, tr::ElementKind::kLinkage);
  // −1 · (−1/100) · (−1/2) · (1/121) · 1
  EXPECT_DOUBLE_EQ(t.elements[1].linear.speed_ratio, -0.01 * 0.5 / 121.0);
  EXPECT_NEAR(t.elements[1].linear.offset, 10 * std::numbers::pi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(t.elements[2].linear.speed_ratio, 0.01);
  EXPECT_EQ(t.motors[2].encoder.kind, tr::EncoderKind::kIncremental);
  EXPECT_EQ(t.motors[2].encoder.direction, -1);
  EXPECT_DOUBLE_EQ(t.motors[2].encoder.offset, 0.5);
  EXPECT_DOUBLE_EQ(t.motors[2].limits.torque, 2.0);
  EXPECT_EQ(t.motors[0].name, "j1");
  EXPECT_DOUBLE_EQ(t.coupling(2, 1), -1.5);
  EXPECT_DOUBLE_EQ(t.coupling(2, 2), 1.5);
  EXPECT_DOUBLE_EQ(t.q0[1], 0.1);
}

TEST(TransmissionLoader, LinkageReachingADeadCentreNamesElementAndAngle) {
  kin::Model m = model(1);
  m.joints[0].limits.position_max = 89.5 * std::numbers::pi / 180;  // γ up to 179.5°
  const Loaded l = read("transmission:\n  motors:\n" + screw_motor("[0.21, 0.6999]"), m);
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("transmission.motors[0].element"), std::string::npos) << l.errors;
  EXPECT_NE(l.errors.find("dead centres"), std::string::npos) << l.errors;
  EXPECT_NE(l.errors.find("to 179.5 deg"), std::string::npos) << l.errors;
}

TEST(TransmissionLoader, JointRangeLeavingTheStrokeNamesTheLengths) {
  kin::Model m = model(1);
  m.joints[0].limits.position_max = 60 * std::numbers::pi / 180;  // γ = 150°: s = 0.678 m
  const Loaded l = read("transmission:\n  motors:\n" + screw_motor(), m);
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("robot.yaml:5:"), std::string::npos) << l.errors;
  EXPECT_NE(l.errors.find("transmission.motors[0].element: expected the joint range inside the "
                          "actuator stroke [0.33, 0.66] m, found actuator length from"),
            std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("from 0.396395 to 0.678127 m"), std::string::npos) << l.errors;
}

TEST(TransmissionLoader, StrokeBeyondTheTriangleIsRejected) {
  const Loaded l = read("transmission:\n  motors:\n" + screw_motor("[0.1, 0.66]"), model(1));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("transmission.motors[0].element.stroke: expected a stroke strictly "
                          "between the dead centres |BC−BD| = 0.2 m"),
            std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("found [0.1, 0.66]"), std::string::npos) << l.errors;
}

TEST(TransmissionLoader, SingularCouplingNamesBlockAndDeterminant) {
  const std::string yaml = "transmission:\n  motors:\n" + kEncoder + kReducer + kEncoder +
                           kReducer +
                           "  coupling:\n"
                           "    - type: matrix\n"
                           "      joints: [1, 2]\n"
                           "      rows: [[1, 2], [2, 4]]\n";
  const Loaded l = read(yaml, model(2));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("transmission.coupling[0]: expected an invertible coupling matrix"),
            std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("determinant 0 of [[1, 2], [2, 4]]"), std::string::npos) << l.errors;
}

TEST(TransmissionLoader, SingularWristFromToothCounts) {
  // (5-4) with Z8/Z7 = 0 is impossible (teeth ≥ 1), but a raw-matrix wrist can be singular;
  // here the concurrent wrist is fine and reads without problems.
  const std::string yaml = "transmission:\n  motors:\n" + kEncoder + kReducer + kEncoder +
                           kReducer + kEncoder + kReducer +
                           "  coupling:\n"
                           "    - {type: concurrent_wrist, joints: [1, 2, 3], "
                           "z: [20, 40, 20, 40, 20, 40, 20, 20, 30, 30]}\n";
  const Loaded l = read(yaml, model(3));
  ASSERT_TRUE(l.t) << l.errors;
  EXPECT_DOUBLE_EQ(l.t->coupling(2, 0), -1.0);
  EXPECT_DOUBLE_EQ(l.t->coupling(2, 2), 8.0);
}

TEST(TransmissionLoader, ZeroAndNaNRatiosNameTheValue) {
  Loaded l =
      read("transmission:\n  motors:\n" + kEncoder + "      element: {type: reducer, ratio: 0}\n",
           model(1));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("transmission.motors[0].element.ratio: expected a nonzero reduction "
                          "ratio, found '0'"),
            std::string::npos)
      << l.errors;
  l = read("transmission:\n  motors:\n" + kEncoder +
               "      element: {type: reducer, stages: [{ratio: .nan}]}\n",
           model(1));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("transmission.motors[0].element.stages[0].ratio: expected a finite "
                          "number, found '.nan'"),
            std::string::npos)
      << l.errors;
}

TEST(TransmissionLoader, ToothCountProblems) {
  const Loaded l =
      read("transmission:\n  motors:\n" + kEncoder +
               "      element:\n        type: reducer\n        stages:\n"
               "          - harmonic_drive: {flexspline_teeth: 202, circular_spline_teeth: 200}\n"
               "          - rv: {z1: 10, z2: 30, z3: 40, z4: 40}\n"
               "          - chain: {driving_teeth: 0, driven_teeth: 18}\n",
           model(1));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("stages[0].harmonic_drive.circular_spline_teeth: expected more "
                          "circular-spline than flexspline teeth"),
            std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("stages[1].rv.z4: expected a pin count Z4 different"), std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("stages[2].chain.driving_teeth: expected an integer in [1, 100000], "
                          "found '0'"),
            std::string::npos)
      << l.errors;
}

TEST(TransmissionLoader, StructuralProblems) {
  const std::string yaml = "transmission:\n  motors:\n" + kEncoder + kReducer +
                           "    - encoder: {type: incremental, counts_per_rev: 4000}\n" +
                           "      element: {type: linkage, actuator: ball_screw, laed: 0.005}\n" +
                           "  coupling:\n"
                           "    - {type: scara_wrist, joints: [1, 2]}\n"
                           "    - {type: bevel_differential, joints: [1, 3], za: 1, zb: 1}\n"
                           "    - {type: bevel_differential, joints: [3, 1], za: 1, zb: 1}\n";
  const Loaded l = read(yaml, model(3));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("transmission.motors: expected one motor per joint (3 entries), found 2"),
            std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("encoder: expected a key 'home_position'"), std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("element.laed: expected a known key (did you mean 'lead'?)"),
            std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("coupling[0].joints: expected 3 joints for this coupling, found 2"),
            std::string::npos)
      << l.errors;
  EXPECT_NE(l.errors.find("coupling[2].joints: expected each joint in at most one coupling block, "
                          "found joint 3 also in coupling[1]"),
            std::string::npos)
      << l.errors;
}

TEST(TransmissionLoader, Fig220GeometryAndHydraulicCylinder) {
  // fig. 2-20 as the book writes it: θ'3 = atan(GE/FE) + acos((HG² − GF² − HF²)/(−2·GF·HF)),
  // here driven by a cylinder (φ = piston position, HG = φ + s0), plus a mounting offset.
  const std::string yaml = "transmission:\n  motors:\n" + kEncoder +
                           "      element:\n"
                           "        type: linkage\n"
                           "        actuator: hydraulic_cylinder\n"
                           "        geometry: fig_2_20\n"
                           "        GF: 0.20\n"
                           "        HF: 0.40\n"
                           "        GE: 0.05\n"
                           "        FE: 0.25\n"
                           "        offset: -91.31 deg\n"
                           "        s0: 0.447\n"
                           "        stroke: [0.30, 0.55]\n";
  const Loaded l = read(yaml, model(1));
  ASSERT_TRUE(l.t) << l.errors;
  EXPECT_EQ(l.t->motors[0].element, "hydraulic-cylinder linkage (fig. 2-20)");
  for (double x = -0.1; x <= 0.08; x += 0.01) {
    tr::ScalarMap g;
    ASSERT_EQ(tr::element_forward(l.t->elements[0], x, g), tr::Result::kOk);
    const double hg = x + 0.447;
    const double book = std::atan(0.05 / 0.25) +
                        std::acos((hg * hg - 0.04 - 0.16) / (-2 * 0.20 * 0.40)) -
                        91.31 * std::numbers::pi / 180;
    EXPECT_NEAR(g.value, book, 1e-14);
  }
}

TEST(TransmissionLoader, CouplingJointListsAreChecked) {
  const std::string motors =
      "transmission:\n  motors:\n" + kEncoder + kReducer + kEncoder + kReducer;
  Loaded l = read(motors +
                      "  coupling:\n"
                      "    - {type: matrix, joints: [1, 2, 1], rows: [[1,0,0],[0,1,0],[0,0,1]]}\n",
                  model(2));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("coupling[0].joints: expected 1..2 joints, found 3 entries"),
            std::string::npos)
      << l.errors;
  l = read(motors + "  coupling:\n    - {type: bevel_differential, joints: [2, 2], za: 1, zb: 2}\n",
           model(2));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("coupling[0].joints: expected each joint once in a coupling block, "
                          "found joint 2 twice"),
            std::string::npos)
      << l.errors;
}

TEST(TransmissionLoader, ModelTooLargeIsAProblemNotACrash) {
  const Loaded l = read("transmission:\n  motors: []\n", model(9));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("expected a robot model with 1..8 joints, found 9 joints"),
            std::string::npos)
      << l.errors;
}

}  // namespace
}  // namespace jointd::config

namespace jointd::config {
namespace {

// A motor's stiffness: read as given (N·m/rad at a reducer's output, N/m along a screw), absent
// means rigid, and only a positive number is one.
TEST(TransmissionLoader, StiffnessIsReadPerMotorAndMustBePositive) {
  Loaded l = read("transmission:\n  motors:\n" + kEncoder + kReducer + "      stiffness: 3.0e4\n" +
                      screw_motor() + "      stiffness: 1.0e6\n",
                  model(2));
  ASSERT_TRUE(l.t) << l.errors;
  EXPECT_EQ(l.t->stiffness[0], 3.0e4);
  EXPECT_EQ(l.t->stiffness[1], 1.0e6);
  l = read("transmission:\n  motors:\n" + kEncoder + kReducer, model(1));
  ASSERT_TRUE(l.t) << l.errors;
  EXPECT_EQ(l.t->stiffness[0], 0.0);
  l = read("transmission:\n  motors:\n" + kEncoder + kReducer + "      stiffness: -5\n", model(1));
  EXPECT_FALSE(l.t);
  EXPECT_NE(l.errors.find("transmission.motors[0].stiffness"), std::string::npos) << l.errors;
  EXPECT_NE(l.errors.find("'-5'"), std::string::npos) << l.errors;
}

}  // namespace
}  // namespace jointd::config
