#include "controller_config/servo_gains.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <fstream>
#include <sstream>

#include "daemon/check_config.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace jointd::daemon {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string shipped(const char* name) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

// hydraulic2.yaml with jointd closing both loops through cst drives (a drive's "torque" on a
// valve is the valve command: 1 = full spool) and the given Pgains (valve command per metre).
// The lift's Coulomb friction is taken out: its tanh regularisation (slope F_c/v_s = 4e5 N·s/m
// at rest) damps small oscillations that the linear model (4-36) knows nothing of.
std::string hydraulic_file(const std::string& name, double lift_pgain, double reach_pgain) {
  std::string text = read(shipped("hydraulic2"));
  text = text.substr(0, text.find("\ncanopen:")) + "\n";  // its valves: cst drives instead
  const std::string fc = "coulomb_friction: 400";
  text.replace(text.find(fc), fc.size(), "coulomb_friction: 0");
  std::ostringstream o;
  o << text << "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n"
    << "      uri: udp://127.0.0.1:15201?local=15200\n      drives:\n";
  for (const char* j : {"lift", "reach"})
    o << "        - name: " << j << "\n          node: " << (j[0] == 'l' ? 1 : 2)
      << "\n          mode: cst\n"
         "          scaling: {counts_per_rev: 628319, velocity_units_per_rev_s: 628319, "
         "rated_torque: 1.0}\n"
         "          rpdo:\n            - {number: 1, transmission_type: 1, map: [controlword, "
         "target_torque]}\n"
         "          tpdo:\n            - {number: 1, transmission_type: 1, map: [statusword, "
         "position_actual]}\n";
  o << std::setprecision(17) << "controller:\n  pid:\n    lift: {Pgain: " << lift_pgain
    << "}\n    reach: {Pgain: " << reach_pgain << "}\n";
  return write(name, o.str());
}

// The lift's P loop on the rig plant (rig/plants/hydraulic_servo, valve lag and all): valve
// command = Pgain (y_d − y) at the plant's substep, a 20 mm step. Returns the mean of the
// error's successive peaks in each 0.5 s from 1 s on (the step's approach is over by then).
struct StepRun {
  std::vector<double> envelope;
  double final_error = 0.0;
};
StepRun lift_step(const ControllerConfig& c, double pgain) {
  const rig::HydraulicServoParams& p = c.plants->axes[0].hydraulic;
  const double h = c.plants->substep, target = 0.02, t_end = 3.0;
  rig::HydraulicServoState s = rig::hydraulic_centred_state(p);
  StepRun r;
  double e1 = 0.0, e2 = 0.0, sum = 0.0;
  int count = 0;
  const int steps = static_cast<int>(t_end / h), per_window = static_cast<int>(0.5 / h);
  for (int k = 0; k < steps; ++k) {
    rig::hydraulic_servo_step(p, s, {.valve_command = pgain * (target - s.position)}, h);
    const double e = s.position - target;
    if (k * h >= 1.0 && e1 > e2 && e1 >= e) {
      sum += std::abs(e1);
      ++count;
    }
    if (k * h >= 1.0 && (k + 1) % per_window == 0) {
      r.envelope.push_back(count > 0 ? sum / count : 0.0);
      sum = 0.0;
      count = 0;
    }
    e2 = e1;
    e1 = e;
  }
  r.final_error = s.position - target;
  return r;
}

// Must-show (issue 12): the stability limit K_v < 2 ζ_h ω_h (4-37) is real. The same axis with
// K_v just below the computed limit settles on the rig's plant, 1.5× above it oscillates with
// growing amplitude, and --check-config refuses that second file, naming the axis, the gain and
// the limit.
TEST(ServoGains, HydraulicStabilityLimitIsRealAndRefused) {
  const ControllerConfig base = load_controller_config(hydraulic_file("gains_probe.yaml", 1, 1));
  const std::vector<AxisGains> rows = servo_gains(base);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].loop, AxisGains::Loop::kHydraulic);
  const control::tuning::HydraulicLoop& l = *rows[0].hydraulic;
  const double limit_pgain = control::tuning::hydraulic_gain_for(*rows[0].cylinder, l.K_v_limit);
  const double reach_ok = 0.5 * control::tuning::hydraulic_gain_for(
                                    *rows[1].cylinder, rows[1].hydraulic->K_v_limit);

  const std::string below = hydraulic_file("gains_below.yaml", 0.95 * limit_pgain, reach_ok);
  const std::string above = hydraulic_file("gains_above.yaml", 1.5 * limit_pgain, reach_ok);
  std::ostringstream out1, err1, out2, err2;
  EXPECT_EQ(check_config({below, std::nullopt}, out1, err1), 0) << err1.str();
  EXPECT_NE(out1.str().find("limit 2 zeta_h w_h"), std::string::npos) << out1.str();
  ASSERT_EQ(check_config({above, std::nullopt}, out2, err2), 2) << out2.str();
  EXPECT_NE(err2.str().find("joint lift: controller.pid.lift.Pgain"), std::string::npos)
      << err2.str();
  std::ostringstream limit;
  limit << std::setprecision(4) << l.K_v_limit;
  EXPECT_NE(err2.str().find("stability limit 2 zeta_h w_h = " + limit.str() + " 1/s"),
            std::string::npos)
      << err2.str();
  EXPECT_EQ(err2.str().find("joint reach"), std::string::npos) << err2.str();

  const ControllerConfig cb = load_controller_config(below), ca = load_controller_config(above);
  const StepRun settles = lift_step(cb, cb.pid[0].pgain), grows = lift_step(ca, ca.pid[0].pgain);
  ASSERT_EQ(settles.envelope.size(), 4u);
  ASSERT_EQ(grows.envelope.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    std::printf("lift, 0.5 s window %zu from 1 s: mean peak |error| at 0.95 x limit %.3g m, at "
                "1.5 x limit %.3g m\n",
                k, settles.envelope[k], grows.envelope[k]);
  std::printf("K_v limit %.4g 1/s; final error at 0.95 x %.3g m; envelope growth at 1.5 x: %.3g "
              "over 1.5 s\n",
              l.K_v_limit, settles.final_error, grows.envelope[3] / grows.envelope[0]);
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_LT(settles.envelope[k], settles.envelope[k - 1]) << "window " << k;
    EXPECT_GT(grows.envelope[k], 1.1 * grows.envelope[k - 1]) << "window " << k;
  }
  EXPECT_LT(std::abs(settles.final_error), 1e-5);
  EXPECT_GT(grows.envelope[3], 2.0 * grows.envelope[0]);
  EXPECT_GT(grows.envelope[3], 1e-4);  // a tenth of a millimetre and growing: not round-off
}

// A mixed arm's axes have their plants in their drives' own entries (drives: plants: drives:),
// not in an arm's axes: — the cylinders are modelled as hydraulic2's, the wrist's motor as a DC
// motor, and a lift gain above the cylinder's limit is refused as on hydraulic2.
TEST(ServoGains, AMixedArmsDrivesCarryTheirAxesModels) {
  const ControllerConfig c = load_controller_config(shipped("mixed3"));
  const std::vector<AxisGains> rows = servo_gains(c);
  ASSERT_EQ(rows.size(), 3u);
  for (int k : {0, 1}) {
    ASSERT_EQ(rows[k].loop, AxisGains::Loop::kHydraulic) << rows[k].name;
    EXPECT_GT(rows[k].hydraulic->K_v_limit, 1.0) << rows[k].name;
    EXPECT_GT(rows[k].hydraulic->K_v, 0.0) << rows[k].name;
    EXPECT_TRUE(rows[k].hydraulic->stable) << rows[k].name;
    EXPECT_EQ(rows[k].source, "controller.pid." + rows[k].name + ".Pgain");
  }
  EXPECT_EQ(rows[2].loop, AxisGains::Loop::kDrive);
  ASSERT_TRUE(rows[2].dc_axis) << "the wrist's DC motor";
  EXPECT_GT(rows[2].dc_axis->motor.K_a, 0.0);
  EXPECT_TRUE(unstable_loops(rows).empty());

  std::string text = read(shipped("mixed3"));
  const std::string lift = "lift: {Pgain: 15,";
  ASSERT_NE(text.find(lift), std::string::npos);
  text.replace(text.find(lift), lift.size(), "lift: {Pgain: 1500,");
  const std::string file = write("mixed3_lift_above.yaml", text);
  std::ostringstream out, err;
  EXPECT_EQ(check_config({file, std::nullopt}, out, err), 2) << out.str();
  EXPECT_NE(err.str().find("joint lift: controller.pid.lift.Pgain"), std::string::npos)
      << err.str();
}

TEST(ServoGains, ShippedArcwelderWaistIsTheBooksLoop) {
  const ControllerConfig c = load_controller_config(shipped("arcwelder5"));
  const std::vector<AxisGains> rows = servo_gains(c);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].loop, AxisGains::Loop::kDcVoltage);
  ASSERT_TRUE(rows[0].dc);
  EXPECT_NEAR(rows[0].dc->K, 50.0, 0.05);
  EXPECT_NEAR(rows[0].dc->C, 0.142, 5e-4);
  // The waist's flexspline (K_H 1.27e6) is far above this loop: the rule holds.
  ASSERT_TRUE(rows[0].resonance);
  EXPECT_TRUE(rows[0].resonance->ok);
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_EQ(rows[k].loop, AxisGains::Loop::kDrive);
  EXPECT_TRUE(unstable_loops(rows).empty());
}

TEST(ServoGains, NegativeDampingOfACstLoopIsRefused) {
  // PUMA 560 with jointd closing j1 through a cst drive and a D gain below −f.
  std::string text = read(shipped("puma560"));
  const std::string j1 = "        - name: j1\n          node: 1\n          mode: csp\n";
  text.replace(text.find(j1), j1.size(), "        - name: j1\n          node: 1\n          mode: cst\n");
  const std::string map = "map: [controlword, target_position, torque_offset]";
  text.replace(text.find(map), map.size(), "map: [controlword, target_torque]");
  text += "controller:\n  pid:\n    j1: {Pgain: 20, Dgain: -0.01}\n";
  const std::string file = write("gains_negative_d.yaml", text);
  std::ostringstream out, err;
  EXPECT_EQ(check_config({file, std::nullopt}, out, err), 2);
  EXPECT_NE(err.str().find("joint j1: controller.pid.j1 gives the damping C = "), std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("Dgain above -0.0015"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace jointd::daemon
