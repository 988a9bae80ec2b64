// jointctl plan, called in process: the JSON Lines contract of interfaces.md (result names,
// duration, --sample samples, per-line errors, exit codes).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "control/planner/trajectory_calculator.hpp"
#include "cli/args.hpp"
#include "tests/tools/command_runner.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"

namespace jointd::tools {
namespace {

namespace cp = jointd::control::planner;

using Output = test::CommandOutput;
using test::numbers;

Output run(std::vector<std::string> words, const std::string& input) {
  return test::run_command(run_plan, std::move(words), input);
}

// Two joints, one moving at the start, the second to a moving target.
const char* kTwoJoints =
    R"({"current_position": [0, 1], "current_velocity": [0.2, 0], "current_acceleration": [0, 0.5],)"
    R"( "target_position": [1.5, -0.5], "target_velocity": [0, 0.3], "target_acceleration": [0, 0],)"
    R"( "max_velocity": [1, 2], "max_acceleration": [2, 3], "max_jerk": [10, 20]})";

cp::InputParameter two_joints_input() {
  cp::InputParameter in;
  in.dofs = 2;
  in.current_position = {0, 1};
  in.current_velocity = {0.2, 0};
  in.current_acceleration = {0, 0.5};
  in.target_position = {1.5, -0.5};
  in.target_velocity = {0, 0.3};
  in.max_velocity = {1, 2};
  in.max_acceleration = {2, 3};
  in.max_jerk = {10, 20};
  return in;
}

TEST(PlanCommand, DurationIsTheLibrarysSynchronizedDuration) {
  const Output r = run({}, std::string(kTwoJoints) + "\n");
  EXPECT_EQ(r.code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_EQ(r.lines[0].at("result").get<std::string>(), "ok");
  cp::TrajectoryCalculator calc;
  cp::Trajectory traj;
  ASSERT_EQ(calc.calculate(two_joints_input(), traj), cp::Result::kWorking);
  EXPECT_EQ(r.lines[0].at("duration").get<double>(), traj.duration);
  EXPECT_FALSE(r.lines[0].contains("samples"));  // only with --sample
}

TEST(PlanCommand, SynchronizationNoneIsTheSlowestJointAlone) {
  std::string line = kTwoJoints;
  line.insert(line.size() - 1, R"(, "synchronization": "none")");
  const Output r = run({}, line + "\n");
  ASSERT_EQ(r.code, 0);
  cp::InputParameter in = two_joints_input();
  cp::TrajectoryCalculator calc;
  cp::Trajectory traj;
  double slowest = 0.0;
  for (int i = 0; i < 2; ++i) {
    cp::InputParameter one = in;
    one.synchronization = cp::Synchronization::kNone;
    ASSERT_EQ(calc.calculate(one, traj), cp::Result::kWorking);
    slowest = std::max(slowest, traj.profiles[i].duration);
  }
  EXPECT_NEAR(r.lines[0].at("duration").get<double>(), slowest, 1e-12);
}

TEST(PlanCommand, SamplesCoverTheTrajectoryFromStartToTarget) {
  const double dt = 0.01;
  const Output r = run({"--sample", "0.01"}, std::string(kTwoJoints) + "\n");
  ASSERT_EQ(r.code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  const double duration = r.lines[0].at("duration").get<double>();
  const auto& samples = r.lines[0].at("samples");
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(std::ceil(duration / dt - 1e-9)) + 1);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const json::Value& s = samples[k];
    const double t = s.at("t").get<double>();
    EXPECT_NEAR(t, std::min(k * dt, duration), 1e-12);
    for (const char* key : {"position", "velocity", "acceleration", "jerk"})
      ASSERT_EQ(numbers(s.at(key)).size(), 2u) << key;
    // Within the limits at every sample.
    const std::vector<double> v = numbers(s.at("velocity"));
    const std::vector<double> a = numbers(s.at("acceleration"));
    const std::vector<double> j = numbers(s.at("jerk"));
    EXPECT_LE(std::fabs(v[0]), 1 + 1e-9);
    EXPECT_LE(std::fabs(v[1]), 2 + 1e-9);
    EXPECT_LE(std::fabs(a[0]), 2 + 1e-9);
    EXPECT_LE(std::fabs(a[1]), 3 + 1e-9);
    EXPECT_LE(std::fabs(j[0]), 10 * (1 + 1e-12));
    EXPECT_LE(std::fabs(j[1]), 20 * (1 + 1e-12));
  }
  const std::vector<double> p0 = numbers(samples.front().at("position"));
  EXPECT_DOUBLE_EQ(p0[0], 0.0);
  EXPECT_DOUBLE_EQ(p0[1], 1.0);
  EXPECT_DOUBLE_EQ(samples.back().at("t").get<double>(), duration);
  const std::vector<double> pe = numbers(samples.back().at("position"));
  const std::vector<double> ve = numbers(samples.back().at("velocity"));
  EXPECT_NEAR(pe[0], 1.5, 1e-8);
  EXPECT_NEAR(pe[1], -0.5, 1e-8);
  EXPECT_NEAR(ve[0], 0.0, 1e-8);
  EXPECT_NEAR(ve[1], 0.3, 1e-8);
}

// A well-formed request the planner refuses is a failed line (exit 1, as the README says) in the
// one error shape: {"error": sentence}, with the result name and the joint (numbered from 1, as
// in status, events and acks) beside it.
TEST(PlanCommand, PlannerRefusalIsAFailedLineWithTheSentenceAndTheResultName) {
  // max_jerk 0 for the second joint.
  std::string line = kTwoJoints;
  line.replace(line.find("[10, 20]"), 8, "[10, 0]");
  const Output r = run({}, std::string(kTwoJoints) + "\n" + line + "\n");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_EQ(r.lines[0].at("result").get<std::string>(), "ok");
  const json::Value& refused = r.lines[1];
  ASSERT_TRUE(refused.contains("error")) << json::dump(refused);
  EXPECT_EQ(refused.at("error").get<std::string>(),
            "line 2: the planner refused: joint 2: a limit is not positive (max_* must be > 0, "
            "min_* < 0, position min < max)");
  EXPECT_EQ(refused.at("result").get<std::string>(), "non_positive_limit");
  EXPECT_EQ(refused.at("joint").get<double>(), 2.0);
  EXPECT_FALSE(refused.contains("duration"));
  // A target velocity beyond the limit is named as such.
  std::string fast = kTwoJoints;
  fast.replace(fast.find("\"target_velocity\": [0, 0.3]"), 27, "\"target_velocity\": [0, 2.5]");
  const Output f = run({}, fast + "\n");
  EXPECT_EQ(f.code, 1);
  EXPECT_EQ(f.lines[0].at("result").get<std::string>(), "target_velocity_outside_limits");
  EXPECT_NE(f.lines[0].at("error").get<std::string>().find(
                "joint 2: the target velocity is outside [min_velocity, max_velocity]"),
            std::string::npos);
}

TEST(PlanCommand, BadLinesAreReportedInPlaceAndTheBatchContinues) {
  std::string missing = kTwoJoints;
  missing.replace(missing.find(R"("max_jerk": [10, 20])"), 20, R"("jerk": [10, 20])");
  std::string short_vector = kTwoJoints;
  short_vector.replace(short_vector.find("[1, 2]"), 6, "[1]");
  std::string bad_sync = kTwoJoints;
  bad_sync.insert(bad_sync.size() - 1, R"(, "synchronization": "fast")");
  const std::string input = std::string(kTwoJoints) + "\n" + missing + "\n" + short_vector + "\n" +
                            bad_sync + "\nnot json\n" + kTwoJoints + "\n";
  const Output r = run({}, input);
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 6u);
  EXPECT_EQ(r.lines[0].at("result").get<std::string>(), "ok");
  EXPECT_EQ(r.lines[5].at("result").get<std::string>(), "ok");
  auto error = [&](int i) {
    const json::Value* e = json::find(r.lines[static_cast<std::size_t>(i)], "error");
    return e ? e->get<std::string>() : std::string("(no error)");
  };
  EXPECT_NE(error(1).find("line 2"), std::string::npos) << error(1);
  EXPECT_NE(error(1).find("jerk"), std::string::npos) << error(1);
  EXPECT_NE(error(2).find("line 3"), std::string::npos) << error(2);
  EXPECT_NE(error(2).find("max_velocity"), std::string::npos) << error(2);
  EXPECT_NE(error(3).find("line 4"), std::string::npos) << error(3);
  EXPECT_NE(error(3).find("synchronization"), std::string::npos) << error(3);
  EXPECT_NE(error(4).find("line 5"), std::string::npos) << error(4);
}

TEST(PlanCommand, TooManyJointsIsALineError) {
  const std::string nine = "[0,0,0,0,0,0,0,0,0]";
  const Output r = run({}, "{\"current_position\": " + nine + "}\n");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_NE(r.lines[0].at("error").get<std::string>().find("current_position"), std::string::npos);
}

TEST(PlanCommand, UsageErrorsThrowBeforeReadingInput) {
  // jointctl turns cli::UsageError into exit status 2 with nothing on stdout.
  EXPECT_THROW(run({"--sample", "0"}, std::string(kTwoJoints) + "\n"), cli::UsageError);
  EXPECT_THROW(run({"--sample", "-1"}, std::string(kTwoJoints) + "\n"), cli::UsageError);
  EXPECT_THROW(run({"--robot", "puma560"}, std::string(kTwoJoints) + "\n"), cli::UsageError);
}

}  // namespace
}  // namespace jointd::tools
