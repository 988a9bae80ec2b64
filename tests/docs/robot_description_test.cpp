// The worked example of docs/robot-description.md is a test input: the fenced yaml block after
// the `<!-- example: arm3 -->` marker, taken from the Markdown at test time (there is no second
// copy). It passes `jointd --check-config`; jointd starts on the in-process rig with it and
// jointctl moves each joint in turn to a target that the status then shows; and, in process,
// the same moves end on the target in the rig's *true* joint angles (the file's signs and ratios
// agree with the plant, so no joint moves the wrong way or drags another along).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/daemon/support/arm.hpp"
#include "tests/support/loop_priority.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/last_json_line.hpp"
#include "tools/json.hpp"

namespace jointd::test {
namespace {

const std::string kBin = std::string(JOINTD_BINARY_DIR) + "/bin/";
const std::string kDoc = std::string(JOINTD_SOURCE_DIR) + "/docs/robot-description.md";
const std::string kMarker = "<!-- example: arm3 -->";

// The fenced ```yaml block that follows the marker line (blank lines between are allowed).
// Empty with *why set when the marker is missing, repeated, or not followed by a yaml block.
std::string example_block(const std::string& markdown, std::string* why) {
  const std::size_t at = markdown.find(kMarker);
  if (at == std::string::npos) {
    *why = "no '" + kMarker + "' in " + kDoc;
    return "";
  }
  if (markdown.find(kMarker, at + kMarker.size()) != std::string::npos) {
    *why = "'" + kMarker + "' twice in " + kDoc;
    return "";
  }
  std::istringstream in(markdown.substr(at + kMarker.size()));
  std::string line, block;
  std::getline(in, line);  // the rest of the marker's line
  while (std::getline(in, line) && line.empty()) {
  }
  if (line != "```yaml") {
    *why = "the marker is followed by '" + line + "', not a ```yaml fence";
    return "";
  }
  while (std::getline(in, line)) {
    if (line == "```") return block;
    block += line + '\n';
  }
  *why = "the yaml block after the marker is not closed";
  return "";
}

// The example written to a file of this test run (jointd reads files); empty if there is none.
std::string example_file(const std::string& tag) {
  std::string why;
  const std::string yaml = example_block(daemon::file_text(kDoc), &why);
  if (yaml.empty()) {
    ADD_FAILURE() << why;
    return "";
  }
  const std::string file = std::string(JOINTD_BINARY_DIR) + "/robot-description-arm3-" + tag +
                           "-" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << yaml;
  return file;
}

// The targets, one joint more per move, so a joint that moves with another shows.
const double kTargets[3][3] = {{0.3, 0, 0}, {0.3, -0.4, 0}, {0.3, -0.4, 0.5}};

TEST(RobotDescriptionExample, TheExtractorFindsTheBlockAndSaysWhyWhenItCannot) {
  std::string why;
  EXPECT_EQ(example_block("x\n" + kMarker + "\n\n```yaml\nname: a\n```\n", &why), "name: a\n");
  EXPECT_EQ(example_block("no marker", &why), "");
  EXPECT_NE(why.find("no '<!-- example: arm3 -->'"), std::string::npos) << why;
  EXPECT_EQ(example_block(kMarker + "\n```sh\nls\n```\n", &why), "");
  EXPECT_NE(why.find("not a ```yaml fence"), std::string::npos) << why;
  EXPECT_EQ(example_block(kMarker + "\n```yaml\nname: a\n", &why), "");
  EXPECT_NE(why.find("not closed"), std::string::npos) << why;
}

TEST(RobotDescriptionExample, PassesCheckConfig) {
  const std::string file = example_file("check");
  ASSERT_FALSE(file.empty());
  const RunResult r = run_program({kBin + "jointd", "--check-config", "--config", file}, 60);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("configuration ok"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.out.find("robot arm3: 3 joints"), std::string::npos) << r.out;
  std::remove(file.c_str());
}

TEST(RobotDescriptionExample, StartsOnTheInProcessRigAndEachJointReachesItsTarget) {
  const std::string file = example_file("run");
  ASSERT_FALSE(file.empty());
  // 230..232: the DDS domains no other test uses (jointd_process_test 100..229, the DDS
  // tests 10..99).
  const std::string domain = std::to_string(230 + getpid() % 3);
  Subprocess jd;
  ASSERT_TRUE(jd.start({kBin + "jointd", "--config", file, "--in-process-rig", "--dds-domain",
                        domain, "--rt-priority", test::kLoopPriority, "--duration", "120"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 30)) << jd.err();
  const auto jointctl = [&](std::vector<std::string> words) {
    words.insert(words.begin(), kBin + "jointctl");
    words.insert(words.end(), {"--dds-domain", domain});
    return run_program(words, 60);
  };
  RunResult r = jointctl({"enable", "--timeout", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err << jd.err();
  for (const auto& target : kTargets) {
    const std::string positions = std::to_string(target[0]) + "," + std::to_string(target[1]) +
                                  "," + std::to_string(target[2]);
    r = jointctl({"move", "--positions", positions, "--speed-scale", "0.5", "--wait", "--timeout",
                  "20"});
    ASSERT_EQ(r.exit_code, 0) << positions << "\n" << r.out << r.err << jd.err();
    const json::Value done = last_json_line(r.out);
    const json::Value* q = json::find(done, "positions");
    ASSERT_TRUE(q && q->is_array() && (*q).size() == 3) << r.out;
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_NEAR((*q)[j].get<double>(), target[j], 2e-3)
          << "joint " << j + 1 << " after the move to " << positions;
  }
  r = jointctl({"status", "--count", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json::Value s = last_json_line(r.out);
  ASSERT_TRUE(s.contains("state")) << r.out;
  EXPECT_EQ(s.at("state").get<std::string>(), "active");
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(10), 0) << jd.err();
  EXPECT_EQ(jd.err().find("fault"), std::string::npos) << jd.err();
  std::remove(file.c_str());
}

TEST(RobotDescriptionExample, MovesEndOnTheTargetInTheRigsTrueJointAngles) {
  const std::string file = example_file("truth");
  ASSERT_FALSE(file.empty());
  daemon::Arm arm(file);
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  ASSERT_TRUE(arm.enable());
  for (const auto& target : kTargets) {
    const VectorJ q = Eigen::Vector3d(target[0], target[1], target[2]);
    ASSERT_TRUE(arm.send(arm.move_to(q, 0.5)).accepted());
    ASSERT_TRUE(arm.run_until([&] { return arm.saw(protocol::EventKind::kMotionFinished); }, 5000));
    EXPECT_FALSE(arm.saw(protocol::EventKind::kFault));
    arm.events.clear();
    ASSERT_TRUE(arm.run_until(
        [&] { return (arm.truth_velocity().cwiseAbs().maxCoeff() < 1e-3); }, 1000));
    const VectorJ truth = arm.truth();
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(truth[j], q[j], 5e-3) << "joint " << j + 1 << " (the rig's true angle)";
    std::printf("target %.2f %.2f %.2f: true joint angles %+.2e %+.2e %+.2e rad off at t=%.2f s\n",
                q[0], q[1], q[2], truth[0] - q[0], truth[1] - q[1], truth[2] - q[2],
                static_cast<double>(arm.rig.now_ns()) * 1e-9);
  }
  EXPECT_EQ(arm.controller.state(), protocol::ControllerState::kActive);
  std::remove(file.c_str());
}

}  // namespace
}  // namespace jointd::test
