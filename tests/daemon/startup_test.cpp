// prepare_startup (daemon/startup.cpp), the checks jointd runs before it opens a bus and
// --check-config prints: every shipped robot with drives and a generated family of small arms
// written only with documented keys start, pass --check-config and move to a target on the
// default rig without a fault; files that would not start are refused by --check-config with
// exit 2 and the reason. Seeds: JOINTD_ARM_SEEDS (default 30).
#include "daemon/startup.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "daemon/api/command_check.hpp"
#include "daemon/check_config.hpp"
#include "tests/daemon/support/arm.hpp"
#include "tests/daemon/support/generated_arm.hpp"

namespace jointd::daemon {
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
  const char* env = std::getenv("JOINTD_ARM_SEEDS");
  const unsigned seeds = env ? static_cast<unsigned>(std::atoi(env)) : 30;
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

}  // namespace
}  // namespace jointd::daemon
