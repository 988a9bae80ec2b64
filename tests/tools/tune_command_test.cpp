#include <gtest/gtest.h>

#include <cmath>

#include "control/tuning/dc_position_loop.hpp"
#include "tests/tools/command_runner.hpp"

namespace jointd::tools {
namespace {

using test::run_command;

double num(const json::Value& v, std::string_view a, std::string_view b = {}) {
  const json::Value* x = json::find(v, a);
  if (x && !b.empty()) x = json::find(*x, b);
  EXPECT_NE(x, nullptr) << a << "." << b << " in " << json::dump(v);
  return x ? x->get<double>() : std::nan("");
}

TEST(TuneCommand, ProposesTheWantedDcLoop) {
  const auto r = run_command(run_tune, {"--robot", "arcwelder5", "--omega", "60", "--zeta",
                                        "0.7", "--joint", "2"}, "");
  ASSERT_EQ(r.code, 0) << r.raw << r.err;
  ASSERT_EQ(r.lines.size(), 1u);
  const json::Value& o = r.lines[0];
  EXPECT_EQ(o.at("name").get<std::string>(), "lower_arm");
  EXPECT_FALSE(o.contains("error"));
  EXPECT_NEAR(num(o, "proposed", "omega0"), 60.0, 1e-9);
  EXPECT_NEAR(num(o, "proposed", "xi"), 0.7, 1e-9);
  // Pgain = J ω0² (a cst torque loop), J the motor-side inertia the command reports.
  EXPECT_NEAR(num(o, "proposed", "Pgain"), num(o, "J_motor") * 3600.0, 1e-9);
  EXPECT_TRUE(o.at("proposed").contains("note"));  // csp: gains for jointd's cst loop
}

TEST(TuneCommand, SaysWhenTheWantedLoopIsOutsideTheLimits) {
  // Above half the waist's lowest mechanical mode: proposed at that bound, refused (exit 1).
  const auto r = run_command(run_tune, {"--robot", "arcwelder5", "--joint", "1", "--omega",
                                        "1e5"}, "");
  ASSERT_EQ(r.code, 1) << r.raw;
  const json::Value& o = r.lines.at(0);
  ASSERT_TRUE(o.contains("error"));
  EXPECT_NE(o.at("error").get<std::string>().find("joint 1 (waist): the wanted omega0 1e+05 rad/s is "
                                              "above"),
            std::string::npos)
      << json::dump(o);
  EXPECT_NEAR(num(o, "proposed", "omega0"), 0.5 * num(o, "omega_mech"), 1e-6);
  // The book's voltage loop: kp in V/rad, and K_m = kp K_a/R_a of the shipped K_m = 50 now.
  EXPECT_TRUE(o.at("proposed").contains("kp"));
  EXPECT_GT(num(o, "now", "omega0"), 0.0);
  // ξ below what the back-EMF alone gives cannot be had without a negative D gain.
  const auto low = run_command(run_tune, {"--robot", "arcwelder5", "--joint", "1", "--omega",
                                          "20", "--zeta", "0.01"}, "");
  EXPECT_EQ(low.code, 1);
  EXPECT_NE(low.lines.at(0).at("error").get<std::string>().find("is below"), std::string::npos);
}

TEST(TuneCommand, DefaultsAndEveryAxis) {
  const auto r = run_command(run_tune, {"--robot", "puma560"}, "");
  ASSERT_EQ(r.code, 0) << r.raw;
  ASSERT_EQ(r.lines.size(), 6u);
  for (const json::Value& o : r.lines) {
    EXPECT_NEAR(num(o, "proposed", "omega0"), 0.5 * num(o, "omega_mech"), 1e-6 * num(o, "omega_mech"));
    EXPECT_NEAR(num(o, "proposed", "xi"), 0.7, 1e-9);
  }
}

TEST(TuneCommand, BadArguments) {
  EXPECT_THROW(run_command(run_tune, {"--robot", "puma560", "--omega", "-3"}, ""), cli::UsageError);
  EXPECT_THROW(run_command(run_tune, {"--robot", "puma560", "--joint", "7"}, ""), cli::UsageError);
  EXPECT_THROW(run_command(run_tune, {"--robot", "puma560", "--omgea", "3"}, ""), cli::UsageError);
}

}  // namespace
}  // namespace jointd::tools
