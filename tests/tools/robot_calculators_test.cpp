// jointctl fk, ik, jacobian, dynamics: JSON Lines contract (interfaces.md), in process.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "config/diagnostics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "tests/support/robots.hpp"
#include "tests/tools/command_runner.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"

namespace jointd::tools {
namespace {

using Outcome = test::CommandOutput;

// `words` start with the subcommand's name, as typed.
Outcome run(CommandFn fn, std::vector<std::string> words, const std::string& input) {
  words.erase(words.begin());
  return test::run_command(fn, std::move(words), input);
}

std::string matrix_json(const Eigen::Matrix4d& m) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (int r = 0; r < 4; ++r) {
    os << (r ? "," : "") << "[";
    for (int c = 0; c < 4; ++c) os << (c ? "," : "") << m(r, c);
    os << "]";
  }
  return os.str() + "]";
}

TEST(FkCommand, PoseMatchesTheLibraryAndBadLinesAreReportedInPlace) {
  const Outcome r = run(run_fk, {"fk", "--robot", "puma560", "--all-frames"},
                    "{\"q\": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}\n{\"q\": [1, 2]}\n[1]\n");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 3u);
  const kin::Model m = test::shipped_robot("puma560");
  kin::Data d(m);
  kin::forward_kinematics(m, d, (VectorJ(6) << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished());
  const json::Value& pose = *r.lines[0].find("pose");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_DOUBLE_EQ(pose.as_array()[static_cast<std::size_t>(i)].as_array()[static_cast<std::size_t>(j)].as_number(),
                       d.oMtool.matrix()(i, j));
  EXPECT_EQ(r.lines[0].find("frames")->as_array().size(), 6u);
  EXPECT_NE(r.lines[1].find("error")->as_string().find("line 2: key 'q'"), std::string::npos);
  EXPECT_NE(r.lines[2].find("error")->as_string().find("line 3"), std::string::npos);
}

TEST(IkCommand, EverySolutionReproducesThePoseAndFlagsFilter) {
  const kin::Model m = test::shipped_robot("puma560");
  kin::Data d(m);
  const VectorJ q = (VectorJ(6) << 0.2, -0.6, 0.5, 0.3, 0.7, -0.2).finished();
  const std::string pose = matrix_json(kin::tool_pose(m, d, q).matrix());
  const Outcome all = run(run_ik, {"ik", "--robot", "puma560"}, "{\"pose\": " + pose + "}\n");
  ASSERT_EQ(all.code, 0);
  const auto& sols = all.lines[0].find("solutions")->as_array();
  ASSERT_GE(sols.size(), 2u);
  for (const json::Value& s : sols) {
    VectorJ qi(6);
    for (int i = 0; i < 6; ++i) qi[i] = s.find("q")->as_array()[static_cast<std::size_t>(i)].as_number();
    EXPECT_LT((kin::tool_pose(m, d, qi).matrix() - kin::tool_pose(m, d, q).matrix()).cwiseAbs().maxCoeff(), 1e-10);
  }
  const Outcome some = run(run_ik, {"ik", "--robot", "puma560"},
                       "{\"pose\": " + pose + ", \"flags\": {\"wrist\": -1}}\n");
  for (const json::Value& s : some.lines[0].find("solutions")->as_array())
    EXPECT_EQ(s.find("flags")->find("wrist")->as_number(), -1.0);
  EXPECT_LT(some.lines[0].find("solutions")->as_array().size(), sols.size());
}

TEST(IkCommand, UnreachableIsAnAnswerAndANonRotationIsAnError) {
  const Outcome r = run(run_ik, {"ik", "--robot", "yg1"},
                    "{\"pose\": [[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}\n"
                    "{\"pose\": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}\n");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_TRUE(r.lines[0].find("solutions")->as_array().empty());
  EXPECT_NE(r.lines[0].find("reason"), nullptr);
  EXPECT_NE(r.lines[1].find("error")->as_string().find("orthonormal"), std::string::npos);
}

TEST(JacobianAndDynamicsCommands, ShapesAndTerms) {
  const Outcome j = run(run_jacobian, {"jacobian", "--robot", "yg1", "--frame", "tool"},
                    "{\"q\": [0, 0.1, 0.2, 0.3, 0.4]}\n");
  ASSERT_EQ(j.code, 0);
  EXPECT_EQ(j.lines[0].find("jacobian")->as_array().size(), 6u);
  EXPECT_EQ(j.lines[0].find("jacobian")->as_array()[0].as_array().size(), 5u);
  const Outcome dyn = run(run_dynamics, {"dynamics", "--robot", "puma560", "--terms"},
                      "{\"q\": [0,0,0,0,0,0], \"qd\": [0,0,0,0,0,0], \"qdd\": [0,0,0,0,0,0]}\n"
                      "{\"q\": [0,0,0,0,0,0], \"qd\": [0,0,0,0,0,0], \"qdd\": [0,0,0,0,0,0], \"wrench\": [1,2]}\n");
  EXPECT_EQ(dyn.code, 1);
  const json::Value& first = dyn.lines[0];
  // At rest τ = G.
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(first.find("tau")->as_array()[i].as_number(), first.find("gravity")->as_array()[i].as_number());
  EXPECT_EQ(first.find("mass_matrix")->as_array().size(), 6u);
  EXPECT_NE(dyn.lines[1].find("error")->as_string().find("wrench"), std::string::npos);
}

// A gravity-only query needs only q: qd and qdd default to zero (they used to be demanded).
TEST(JacobianAndDynamicsCommands, DynamicsVelocityAndAccelerationDefaultToRest) {
  const Outcome dyn =
      run(run_dynamics, {"dynamics", "--robot", "puma560", "--terms"},
          "{\"q\": [0, -0.5, 0.5, 0, 0, 0]}\n"
          "{\"q\": [0, -0.5, 0.5, 0, 0, 0], \"qd\": [0,0,0,0,0,0], \"qdd\": [0,0,0,0,0,0]}\n"
          "{\"q\": [0, -0.5, 0.5, 0, 0, 0], \"qdd\": [0, 1, 0, 0, 0, 0]}\n"
          "{\"q\": [0, -0.5, 0.5, 0, 0, 0], \"qd\": [1]}\n");
  EXPECT_EQ(dyn.code, 1) << "only the short qd fails";
  ASSERT_EQ(dyn.lines.size(), 4u);
  const auto& tau = dyn.lines[0].find("tau")->as_array();
  const auto& gravity = dyn.lines[0].find("gravity")->as_array();
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(tau[i].as_number(), gravity[i].as_number()) << i;
    EXPECT_DOUBLE_EQ(tau[i].as_number(), dyn.lines[1].find("tau")->as_array()[i].as_number());
  }
  EXPECT_GT(std::abs(tau[1].as_number()), 1.0) << "the shoulder holds the arm against gravity";
  EXPECT_NE(dyn.lines[2].find("tau")->as_array()[1].as_number(), tau[1].as_number())
      << "qdd alone is used, qd taken as zero";
  EXPECT_NE(dyn.lines[3].find("error")->as_string().find("key 'qd'"), std::string::npos);
}

TEST(RobotOption, UnknownRobotIsAUsageErrorAndABadFileAConfigError) {
  EXPECT_THROW(run(run_fk, {"fk", "--robot", "nosuch"}, ""), UsageError);
  EXPECT_THROW(run(run_fk, {"fk"}, ""), UsageError);
  const std::string bad = std::string(JOINTD_BINARY_DIR) + "/bad_robot.yaml";
  { std::ofstream(bad) << "name: x\njoints: [{name: a}]\n"; }
  EXPECT_THROW(run(run_fk, {"fk", "--robot", bad}, ""), config::ConfigError);
}

}  // namespace
}  // namespace jointd::tools
