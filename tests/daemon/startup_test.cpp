// prepare_startup (daemon/startup.cpp), the checks jointd runs before it opens a bus and
// --check-config prints: every shipped robot with drives and a generated family of small arms
// written only with documented keys start, pass --check-config and move to a target on the
// default rig without a fault; files that would not start are refused by --check-config with
// exit 2 and the reason. Seeds: JOINTD_ARM_SEEDS (default 30).
#include "daemon/startup.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "daemon/check_config.hpp"
#include "daemon/command_check.hpp"
#include "tests/daemon/support/arm.hpp"
#include "tests/daemon/support/generated_arm.hpp"
#include "tests/support/sweep_size.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

struct Checked {
  int status;
  std::string out, err;
};

Checked check(const std::string& file) {
  std::ostringstream out, err;
  CheckConfigOptions o;
  o.config_file = file;
  const int s = check_config(o, out, err);
  return {s, out.str(), err.str()};
}

// Boots, enables and moves to `target` (joint units) on the in-process rig; "" when the arm's
// true joint angles end within 5 mrad (0.5 mm) of it, each joint having started off the right
// way, with no fault; else what went wrong.
std::string moves_to(const std::string& file, const VectorJ& target) {
  Arm arm(file);
  if (!arm.boot()) return "boot: " + arm.controller.boot_report();
  if (!arm.enable()) return "enable: state " + std::string(to_string(arm.controller.state()));
  const int n = target.size();
  for (int k = 0; k < 250; ++k) arm.cycle();  // the drives take the arm's weight (1 s)
  const VectorJ start = arm.truth();
  if (arm.saw(EventKind::kFault)) {
    const Status& s = arm.controller.status();
    return "fault at rest: " + std::string(control::safety::to_string(s.fault)) + " on joint " +
           std::to_string(s.fault_joint + 1) + " (value " + std::to_string(s.fault_value) + ")";
  }
  const CommandAck a = arm.send(arm.move_to(target, 0.5));
  if (!a.accepted()) return "move refused: " + describe(a, arm.controller.info());
  std::vector<int> first_sign(static_cast<std::size_t>(n), 0);
  const bool done = arm.run_until(
      [&] {
        const VectorJ q = arm.truth();
        for (int j = 0; j < n; ++j)
          if (first_sign[static_cast<std::size_t>(j)] == 0 && std::abs(q[j] - start[j]) > 2e-3)
            first_sign[static_cast<std::size_t>(j)] = q[j] > start[j] ? 1 : -1;
        return arm.saw(EventKind::kMotionFinished) || arm.saw(EventKind::kFault);
      },
      20000);
  std::ostringstream why;
  if (!done) why << "no motion_finished in 80 s; ";
  for (int k = 0; k < 250 && !arm.saw(EventKind::kFault); ++k) arm.cycle();  // settle 1 s
  const Status& s = arm.controller.status();
  if (arm.saw(EventKind::kFault))
    why << "fault " << control::safety::to_string(s.fault) << " on joint " << s.fault_joint + 1
        << " (value " << s.fault_value << "); ";
  const VectorJ q = arm.truth();
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (std::abs(q[j] - target[j]) > 5e-3)
      why << "joint " << j + 1 << " at " << q[j] << " for " << target[j] << "; ";
    const int want = target[j] > start[j] + 2e-3 ? 1 : target[j] < start[j] - 2e-3 ? -1 : 0;
    if (want != 0 && first_sign[k] != want)
      why << "joint " << j + 1 << " started the wrong way; ";
  }
  return why.str();
}

TEST(Startup, ShippedRobotsStartAndCheck) {
  for (const char* name : {"puma560", "yg1", "arcwelder5"}) {
    StartupOptions o;
    o.config = name;
    o.in_process_rig = true;
    const Startup s = prepare_startup(o);
    EXPECT_TRUE(s.refusals.empty()) << name << ": " << s.refusals.front();
    ASSERT_TRUE(s.rig) << name;
    EXPECT_EQ(s.rig_notes.front(), "arm plant: the file's drives: plants:") << name;
    EXPECT_EQ(check(name).status, 0) << name;
  }
}

TEST(Startup, GeneratedArmsStartCheckAndMoveOnTheDefaultRig) {
  const auto seeds = static_cast<unsigned>(jointd::test::sweep_size("JOINTD_ARM_SEEDS", 30));
  unsigned moved = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const GeneratedArm g = generate_arm(seed);
    const std::string file = write("generated_arm_" + std::to_string(seed) + ".yaml", g.yaml);
    const Checked c = check(file);
    ASSERT_EQ(c.status, 0) << "seed " << seed << ": " << c.err << "\n" << g.yaml;
    EXPECT_NE(c.out.find("the rig derives the arm from it"), std::string::npos) << c.out;
    VectorJ target(g.joints);
    for (int j = 0; j < g.joints; ++j) target[j] = g.target[static_cast<std::size_t>(j)];
    const std::string why = moves_to(file, target);
    EXPECT_EQ(why, "") << "seed " << seed << " (" << g.joints << " joints)\n" << g.yaml;
    moved += why.empty() ? 1 : 0;
  }
  std::printf("%u of %u generated arms moved to their target\n", moved, seeds);
}

// Issue 11's arm (three direct-drive joints, rated_torque 20, no drives: plants:) with its
// drives split over two buses: no coupled arm (it must be on one bus), each drive turns a bare
// motor — which must follow too. The old default amplifier (kp 1, ki 1000 on 1 ohm, no
// inductance) rang rail to rail here: the waist went 0.12 rad the wrong way, then a
// following-error fault.
constexpr const char* kIssueArm =
    "name: arm3\n"
    "joints:\n"
    "  - name: waist\n"
    "    alpha: 0 deg\n"
    "    a: 0\n"
    "    d: 0.3\n"
    "    limits: {min: -170 deg, max: 170 deg, velocity: 1.5, acceleration: 4, jerk: 40, effort: 60}\n"
    "    link: {mass: 5, com: [0, 0, 0.1], inertia: [0.05, 0.05, 0.05]}\n"
    "  - name: shoulder\n"
    "    alpha: -90 deg\n"
    "    a: 0\n"
    "    d: 0\n"
    "    limits: {min: -120 deg, max: 120 deg, velocity: 1.5, acceleration: 4, jerk: 40, effort: 80}\n"
    "    link: {mass: 4, com: [0.2, 0, 0], inertia: [0.02, 0.06, 0.06]}\n"
    "  - name: elbow\n"
    "    alpha: 0 deg\n"
    "    a: 0.4\n"
    "    d: 0\n"
    "    limits: {min: -150 deg, max: 150 deg, velocity: 2, acceleration: 5, jerk: 50, effort: 40}\n"
    "    link: {mass: 2, com: [0.15, 0, 0], inertia: [0.01, 0.03, 0.03]}\n"
    "canopen:\n"
    "  cycle_rate: 250\n"
    "  buses:\n"
    "    - name: can0\n"
    "      uri: loopback://arm3\n"
    "      drives:\n"
    "        - name: waist\n"
    "          node: 1\n"
    "          mode: csp\n"
    "          scaling: {counts_per_rev: 131072, rated_torque: 20}\n"
    "          rpdo:\n"
    "            - {number: 1, transmission_type: 1, map: [controlword, target_position]}\n"
    "          tpdo:\n"
    "            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}\n"
    "    - name: can1\n"
    "      uri: loopback://arm3b\n"
    "      drives:\n"
    "        - name: shoulder\n"
    "          node: 2\n"
    "          mode: csp\n"
    "          scaling: {counts_per_rev: 131072, rated_torque: 20}\n"
    "          rpdo:\n"
    "            - {number: 1, transmission_type: 1, map: [controlword, target_position]}\n"
    "          tpdo:\n"
    "            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}\n"
    "        - name: elbow\n"
    "          node: 3\n"
    "          mode: csp\n"
    "          scaling: {counts_per_rev: 131072, rated_torque: 20}\n"
    "          rpdo:\n"
    "            - {number: 1, transmission_type: 1, map: [controlword, target_position]}\n"
    "          tpdo:\n"
    "            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}\n"
;

TEST(Startup, DrivesOnTwoBusesTurnBareMotorsThatFollow) {
  const std::string file = write("two_buses.yaml", kIssueArm);
  const Checked c = check(file);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("each drive turns a bare motor"), std::string::npos) << c.out;
  Arm arm(file);
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  ASSERT_TRUE(arm.enable());
  VectorJ target = arm.measured();
  target[0] += 0.1;
  ASSERT_TRUE(arm.send(arm.move_to(target, 0.1)).accepted());
  double wrong_way = 0;
  ASSERT_TRUE(arm.run_until(
      [&] {
        wrong_way = std::max(wrong_way, -(arm.measured()[0] - (target[0] - 0.1)));
        return arm.saw(EventKind::kMotionFinished) || arm.saw(EventKind::kFault);
      },
      5000));
  for (int k = 0; k < 100; ++k) arm.cycle();
  EXPECT_FALSE(arm.saw(EventKind::kFault));
  EXPECT_NEAR(arm.measured()[0], target[0], 5e-3);
  EXPECT_NEAR(arm.measured()[1], 0.0, 1e-3) << "only the waist was asked to move";
  EXPECT_LT(wrong_way, 1e-3);
}

// One edit of a generated arm's text (the first occurrence of `from`).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Files that would not start: --check-config says why with exit 2, and start-up refuses the
// same file with the same sentence (one function, prepare_startup).
TEST(Startup, FilesThatWouldNotStartAreRefusedWithTheReason) {
  const std::string arm = generate_arm(3).yaml;  // three joints, csp drives j1..j3
  ASSERT_NE(arm.find("name: j3"), std::string::npos);
  const std::string no_canopen = arm.substr(0, arm.find("canopen:"));
  const std::string udp_bus = "      uri: udp://127.0.0.1:15301?local=15300\n";
  const struct {
    const char* what;
    std::string text;
    const char* reason;
  } cases[] = {
      {"no canopen: section", no_canopen, "canopen: expected a canopen: section"},
      {"a drive for no joint", edited(arm, "        - name: j2\n", "        - name: j7\n"),
       "canopen.buses[0].drives[1].name: expected the name of a motor or joint"},
      {"no target in the RPDO", edited(arm, "map: [controlword, target_position]",
                                       "map: [controlword]"),
       "a mapping with target_position"},
      {"a bus over its ceiling", edited(arm, "cycle_rate: 250", "cycle_rate: 4000"),
       "can0"},
      {"a coarse encoder on a direct drive",
       std::regex_replace(
           arm.substr(0, arm.find("transmission:")) + arm.substr(arm.find("canopen:")),
           std::regex("scaling: \\{counts_per_rev: [0-9]+"), "scaling: {counts_per_rev: 16"),
       "one encoder count is"},
      {"loopback and a real bus",
       edited(arm, "      drives:\n",
              "      drives:\n") + "    - name: can1\n" + udp_bus +
           "      drives: []\n",
       "loopback:// (the in-process rig) and the others are not"},
  };
  for (const auto& c : cases) {
    const std::string file = write("refused.yaml", c.text);
    const Checked r = check(file);
    EXPECT_EQ(r.status, 2) << c.what << "\n" << r.out;
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << c.what << ": " << r.err;
    EXPECT_EQ(r.out.find("configuration ok"), std::string::npos) << c.what;
  }
  // The shipped hydraulic arms drive their CiA 408 valves (and mixed3 its electric wrist): they
  // start. A valve named for a joint but without its valve: settings is refused, saying what
  // would drive that motor.
  for (const char* shipped : {"hydraulic2", "mixed3"}) {
    const Checked ok = check(shipped);
    EXPECT_EQ(ok.status, 0) << shipped << "\n" << ok.err;
    EXPECT_NE(ok.out.find("configuration ok"), std::string::npos) << shipped;
  }
  const std::string hydraulic = file_text(robot_file("hydraulic2"));
  const std::string no_valve = std::regex_replace(
      hydraulic, std::regex("          valve:\n            control_mode: spool_closed_loop\n"
                            "            spool_full_scale: 16384\n"
                            "            transducer: \\{counts_per_metre: 100000\\}\n"),
      "", std::regex_constants::format_first_only);
  ASSERT_NE(no_valve, hydraulic);
  const Checked h = check(write("no_valve.yaml", no_valve));
  EXPECT_EQ(h.status, 2);
  EXPECT_NE(h.err.find("canopen.buses[0].drives[0].device_type: expected a CiA 402 drive, or a "
                       "CiA 408 valve with a valve: key, for motor 1 (lift), found profile 408"),
            std::string::npos)
      << h.err;
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// Every shipped arm with its drives: plants: taken out: the rig derives a stand-in from the rest
// of the file, and the arm moves every joint to a target on it, the right way, without a fault.
TEST(Startup, ShippedRobotsMoveOnTheDefaultRigToo) {
  for (const char* name : {"puma560", "yg1", "arcwelder5"}) {
    std::istringstream in(file_text(robot_file(name)));
    std::string text, line;
    bool skipping = false;
    while (std::getline(in, line)) {
      if (line.rfind("drives:", 0) == 0) skipping = true;  // the top-level section
      else if (skipping && !line.empty() && line[0] != ' ' && line[0] != '#') skipping = false;
      if (!skipping) text += line + "\n";
    }
    ASSERT_EQ(text.find("plants:"), std::string::npos) << name;
    const std::string file = write(std::string("no_plants_") + name + ".yaml", text);
    const Checked c = check(file);
    ASSERT_EQ(c.status, 0) << name << ": " << c.err;
    StartupOptions o;  // the file's bus is UDP: the in-process rig as jointd --in-process-rig
    o.config = file;
    o.in_process_rig = true;
    const Startup st = prepare_startup(o);
    ASSERT_TRUE(st.refusals.empty()) << name << ": " << st.refusals.front();
    ASSERT_FALSE(st.rig_notes.empty());
    EXPECT_NE(st.rig_notes.front().find("derives"), std::string::npos) << st.rig_notes.front();
    Arm probe(file);
    const int n = probe.controller.config().robot.nq;
    VectorJ target = VectorJ::Zero(n);
    for (int j = 0; j < n; ++j) target[j] = j % 2 == 0 ? 0.2 : -0.1;
    if (std::string(name) == "yg1") target << 0.2, 0.1, 0.1, 0.2, 0.2;  // inside its coupled limits
    EXPECT_EQ(moves_to(file, target), "") << name;
  }
}

}  // namespace
}  // namespace jointd::daemon
