// tools/param_command: `jointctl param` against jointd running hydraulic2 on its in-process rig
// (a DDS domain of its own): list and get, a set taken (an event in the journal, the new value
// in the list), bad sets refused with the file's sentence and nothing changed (the list before
// and after identical), a limit refused while moving, and save: the robot file with the new
// values, everything else in it (comments, layout) unchanged, read back by jointd's loader.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "controller_config/controller_config.hpp"
#include "tests/daemon/dds/fake_port.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/loop_priority.hpp"

namespace jointd::test {
namespace {

const std::string kRobot = std::string(JOINTD_SOURCE_DIR) + "/config/robots/hydraulic2.yaml";

struct ParamFixture : ::testing::Test {
  int domain = unique_domain();
  Subprocess jointd;

  void SetUp() override {
    ASSERT_TRUE(jointd.start({std::string(JOINTD_PATH), "--config", kRobot, "--in-process-rig",
                              "--dds-domain", std::to_string(domain), "--rt-priority",
                              test::kLoopPriority, "--duration", "300"}, jointd::test::Stdout::kInherit));
    ASSERT_TRUE(jointd.wait_for_stderr("real-time thread", 30)) << jointd.err();
  }
  void TearDown() override {
    kill(jointd.pid(), SIGTERM);
    EXPECT_EQ(jointd.wait_exit(20), 0) << jointd.err();
  }
  RunResult jointctl(std::vector<std::string> words) {
    std::vector<std::string> args{JOINTCTL_PATH};
    args.insert(args.end(), words.begin(), words.end());
    const std::vector<std::string> common{"--dds-domain", std::to_string(domain), "--controller",
                                          "hydraulic2", "--timeout", "10"};
    args.insert(args.end(), common.begin(), common.end());
    return run_program(args, 60);
  }
};

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(ParamFixture, SetsChecksRefusesAndSaves) {
  RunResult r = jointctl({"param", "get", "controller.pid.lift.Pgain"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out,
            "{\"name\":\"controller.pid.lift.Pgain\",\"value\":15,\"unit\":\"\",\"at_rest_only\":false}\n");
  r = jointctl({"param", "set", "controller.pid.lift.Pgain", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"accepted\":true"), std::string::npos) << r.out;
  EXPECT_TRUE(jointd.wait_for_stderr("parameter controller.pid.lift.Pgain 15 -> 20", 10)) << jointd.err();

  const RunResult before = jointctl({"param", "list"});
  ASSERT_EQ(before.exit_code, 0) << before.err;
  EXPECT_NE(before.out.find("{\"name\":\"controller.pid.lift.Pgain\",\"value\":20,"),
            std::string::npos);
  struct Bad {
    std::vector<std::string> words;
    std::string sentence;
  };
  const Bad bad[] = {
      {{"controller.pid.lift.Pgian", "1"},
       "unknown parameter 'controller.pid.lift.Pgian' (did "
       "you mean 'controller.pid.lift.Pgain'?)"},
      {{"controller.pid.lift.Pgain", "fast"},
       "controller.pid.lift.Pgain: expected a number, found 'fast'"},
      {{"controller.feedforward", "2"},
       "controller.feedforward: expected a number in [0, 1], found '2'"},
      {{"controller.pid.lift.maxerrorI", "-1"},
       "controller.pid.lift.maxerrorI: expected a number >= 0"},
      {{"controller.pid.lift.Pgain", "-5"},
       "controller.pid.lift.Pgain: expected a number >= 0 (a negative Pgain feeds the error back "
       "with the wrong sign and the axis runs away; a joint that moves the wrong way gets its "
       "transmission's sign flipped: docs/bring-up.md, Direction checks), found '-5'"},
  };
  for (const Bad& b : bad) {
    std::vector<std::string> w{"param", "set"};
    w.insert(w.end(), b.words.begin(), b.words.end());
    r = jointctl(w);
    EXPECT_EQ(r.exit_code, 1) << b.words[0] << r.out << r.err;
    EXPECT_NE(r.out.find(b.sentence), std::string::npos) << r.out;
    EXPECT_NE(r.err.find(b.sentence), std::string::npos) << r.err;
  }
  r = jointctl({"param", "set", "controller.pid.lift.Pgain"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(jointctl({"param", "list"}).out, before.out);  // nothing changed

  // While moving, a limit is refused; at rest it is taken.
  ASSERT_EQ(jointctl({"enable"}).exit_code, 0);
  // Slow (0.02 m/s, about 4 s): still moving when the next jointctl has found jointd (up to
  // its 1 s discovery mode).
  ASSERT_EQ(jointctl({"move", "--positions", "0.08,0.05", "--speed-scale", "0.05"}).exit_code, 0);
  r = jointctl({"param", "set", "safety.following_error.reach", "0.03"});
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("\"code\":\"moving\""), std::string::npos) << r.out;
  ASSERT_EQ(jointctl({"move", "--positions", "0.08,0.05", "--wait"}).exit_code, 0);
  r = jointctl({"param", "set", "safety.following_error.reach", "0.03"});
  EXPECT_EQ(r.exit_code, 0) << r.out;

  const std::string saved = std::string(JOINTD_BINARY_DIR) + "/param_save_" +
                            std::to_string(domain) + ".yaml";
  r = jointctl({"param", "save", saved, "--from", kRobot});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("{\"name\":\"controller.pid.lift.Pgain\",\"from\":15,\"to\":20}"),
            std::string::npos) << r.out;
  // Only the changed values differ: every other line of the file is kept as it was.
  std::string expected = text_of(kRobot);
  const std::string gain = "lift: {Pgain: 15,";
  expected.replace(expected.find(gain), gain.size(), "lift: {Pgain: 20,");
  const std::string pid_end = "reach: {Pgain: 17, FF1: 2.4}\n";
  expected.replace(expected.find(pid_end), pid_end.size(),
                   pid_end + "safety:\n  following_error: [0.01, 0.03]\n  min_following_error: 0.01\n");
  EXPECT_EQ(text_of(saved), expected);
  const daemon::ControllerConfig c = daemon::load_controller_config(saved);
  EXPECT_EQ(c.pid[0].pgain, 20);
  EXPECT_EQ(c.supervisor.following_error[1], 0.03);
  EXPECT_EQ(c.supervisor.min_following_error[1], 0.01);
}

}  // namespace
}  // namespace jointd::test
