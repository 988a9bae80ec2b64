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
  const json::Value& pose = r.lines[0].at("pose");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_DOUBLE_EQ(pose[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>(),
                       d.oMtool.matrix()(i, j));
  EXPECT_EQ(r.lines[0].at("frames").size(), 6u);
  EXPECT_NE(r.lines[1].at("error").get<std::string>().find("line 2: key 'q'"), std::string::npos);
  EXPECT_NE(r.lines[2].at("error").get<std::string>().find("line 3"), std::string::npos);
}

TEST(IkCommand, EverySolutionReproducesThePoseAndFlagsFilter) {
  const kin::Model m = test::shipped_robot("puma560");
  kin::Data d(m);
  const VectorJ q = (VectorJ(6) << 0.2, -0.6, 0.5, 0.3, 0.7, -0.2).finished();
  const std::string pose = matrix_json(kin::tool_pose(m, d, q).matrix());
  const Outcome all = run(run_ik, {"ik", "--robot", "puma560"}, "{\"pose\": " + pose + "}\n");
  ASSERT_EQ(all.code, 0);
  const auto& sols = all.lines[0].at("solutions");
  ASSERT_GE(sols.size(), 2u);
  for (const json::Value& s : sols) {
    VectorJ qi(6);
    for (int i = 0; i < 6; ++i) qi[i] = s.at("q")[static_cast<std::size_t>(i)].get<double>();
    EXPECT_LT((kin::tool_pose(m, d, qi).matrix() - kin::tool_pose(m, d, q).matrix()).cwiseAbs().maxCoeff(), 1e-10);
  }
  const Outcome some = run(run_ik, {"ik", "--robot", "puma560"},
                       "{\"pose\": " + pose + ", \"flags\": {\"wrist\": -1}}\n");
  for (const json::Value& s : some.lines[0].at("solutions"))
    EXPECT_EQ(s.at("flags").at("wrist").get<double>(), -1.0);
  EXPECT_LT(some.lines[0].at("solutions").size(), sols.size());
}

TEST(IkCommand, UnreachableIsAnAnswerAndANonRotationIsAnError) {
  const Outcome r = run(run_ik, {"ik", "--robot", "yg1"},
                    "{\"pose\": [[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}\n"
                    "{\"pose\": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}\n");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_TRUE(r.lines[0].at("solutions").empty());
  EXPECT_TRUE(r.lines[0].contains("reason"));
  EXPECT_NE(r.lines[1].at("error").get<std::string>().find("orthonormal"), std::string::npos);
}

TEST(JacobianAndDynamicsCommands, ShapesAndTerms) {
  const Outcome j = run(run_jacobian, {"jacobian", "--robot", "yg1", "--frame", "tool"},
                    "{\"q\": [0, 0.1, 0.2, 0.3, 0.4]}\n");
  ASSERT_EQ(j.code, 0);
  EXPECT_EQ(j.lines[0].at("jacobian").size(), 6u);
  EXPECT_EQ(j.lines[0].at("jacobian")[0].size(), 5u);
  const Outcome dyn = run(run_dynamics, {"dynamics", "--robot", "puma560", "--terms"},
                      "{\"q\": [0,0,0,0,0,0], \"qd\": [0,0,0,0,0,0], \"qdd\": [0,0,0,0,0,0]}\n"
                      "{\"q\": [0,0,0,0,0,0], \"qd\": [0,0,0,0,0,0], \"qdd\": [0,0,0,0,0,0], \"wrench\": [1,2]}\n");
  EXPECT_EQ(dyn.code, 1);
  const json::Value& first = dyn.lines[0];
  // At rest τ = G.
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(first.at("tau")[i].get<double>(), first.at("gravity")[i].get<double>());
  EXPECT_EQ(first.at("mass_matrix").size(), 6u);
  EXPECT_NE(dyn.lines[1].at("error").get<std::string>().find("wrench"), std::string::npos);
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
  const auto& tau = dyn.lines[0].at("tau");
  const auto& gravity = dyn.lines[0].at("gravity");
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(tau[i].get<double>(), gravity[i].get<double>()) << i;
    EXPECT_DOUBLE_EQ(tau[i].get<double>(), dyn.lines[1].at("tau")[i].get<double>());
  }
  EXPECT_GT(std::abs(tau[1].get<double>()), 1.0) << "the shoulder holds the arm against gravity";
  EXPECT_NE(dyn.lines[2].at("tau")[1].get<double>(), tau[1].get<double>())
      << "qdd alone is used, qd taken as zero";
  EXPECT_NE(dyn.lines[3].at("error").get<std::string>().find("key 'qd'"), std::string::npos);
}

TEST(RobotOption, UnknownRobotIsAUsageErrorAndABadFileAConfigError) {
  EXPECT_THROW(run(run_fk, {"fk", "--robot", "nosuch"}, ""), cli::UsageError);
  // The sentence lists the shipped robots (all of config/robots) and the nearest name.
  try {
    run(run_fk, {"fk", "--robot", "pumma560"}, "");
    ADD_FAILURE() << "pumma560 was taken";
  } catch (const cli::UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "--robot: 'pumma560' is neither a shipped robot (arcwelder5, hydraulic2, mixed3, "
                 "puma560, puma560_1khz, yg1) nor a readable file (did you mean 'puma560'?)");
  }
  EXPECT_THROW(run(run_fk, {"fk"}, ""), cli::UsageError);
  const std::string bad = std::string(JOINTD_BINARY_DIR) + "/bad_robot.yaml";
  { std::ofstream(bad) << "name: x\njoints: [{name: a}]\n"; }
  EXPECT_THROW(run(run_fk, {"fk", "--robot", bad}, ""), config::ConfigError);
}

}  // namespace
}  // namespace jointd::tools
