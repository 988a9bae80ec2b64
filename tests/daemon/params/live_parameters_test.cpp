// Live parameters: a change is checked as the robot file is (the loader's own sentence for the
// same value in the file), applied between two cycles on the rig, refused while moving where
// the motion depends on it, and every change is an event; a refused one changes nothing.
#include "daemon/params/live_parameters.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>

#include "config/diagnostics.hpp"
#include "daemon/command_check.hpp"
#include "daemon/params/parameter_port.hpp"
#include "tests/daemon/support/arm.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

const std::string kHydraulic = robot_file("hydraulic2");

// The sentence the file's loader gives for `key: value` written into hydraulic2.yaml in place
// of `replaced` (the first problem at `path`).
std::string file_sentence(const std::string& replaced, const std::string& with,
                          const std::string& path) {
  std::string text = file_text(kHydraulic);
  const std::size_t at = text.find(replaced);
  EXPECT_NE(at, std::string::npos) << replaced;
  text.replace(at, replaced.size(), with);
  const std::string file = std::string(JOINTD_BINARY_DIR) + "/live_params_variant.yaml";
  std::ofstream(file) << text;
  try {
    load_controller_config(file);
  } catch (const config::ConfigError& e) {
    for (const config::Problem& p : e.problems())
      if (p.path == path) return p.sentence();
    ADD_FAILURE() << "no problem at " << path << ": " << e.what();
    return "";
  }
  ADD_FAILURE() << "the file loaded with " << with;
  return "";
}

std::string refusal(const LiveParameters& live, const std::string& name, const std::string& v) {
  std::string why;
  EXPECT_FALSE(live.prepare(name, v, why)) << name << " := " << v << " was taken";
  return why;
}

TEST(LiveParameters, NamesTheFileKeysOfEveryLoopJointdCloses) {
  const LiveParameters live(load_controller_config(kHydraulic));
  std::vector<std::string> names;
  for (const ParamSpec& p : live.table()) names.push_back(p.name);
  for (const char* n : {"controller.pid.lift.Pgain", "controller.pid.reach.maxerrorI",
                        "controller.feedforward", "controller.speed_override",
                        "safety.following_error.lift", "safety.min_following_error.reach",
                        "joints.lift.limits.velocity", "joints.reach.limits.jerk"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  // The PUMA's drives close their own loops (csp): no PID of jointd's to tune there.
  const LiveParameters puma(load_controller_config(robot_file("puma560")));
  for (const ParamSpec& p : puma.table()) EXPECT_EQ(p.name.find("controller.pid."), std::string::npos);
  // Clients get the list at first, then after each change only.
  LiveParameters fresh(load_controller_config(kHydraulic));
  ParamList l;
  EXPECT_TRUE(fresh.take_list(l));
  EXPECT_EQ(l.entries.size(), fresh.table().size());
  EXPECT_FALSE(fresh.take_list(l));
}

// jointctl param save reads the file jointd started with, from its own directory: the list
// names it absolutely, whatever path jointd was given.
TEST(LiveParameters, TheListNamesTheRobotFileAbsolutely) {
  const std::filesystem::path here = std::filesystem::current_path();
  const std::filesystem::path dir = std::filesystem::path(kHydraulic).parent_path();
  std::filesystem::current_path(dir);
  LiveParameters live(
      load_controller_config("./" + std::filesystem::path(kHydraulic).filename().string()));
  std::filesystem::current_path(here);
  ParamList l;
  ASSERT_TRUE(live.take_list(l));
  EXPECT_TRUE(std::filesystem::path(l.file).is_absolute()) << l.file;
  EXPECT_TRUE(std::filesystem::equivalent(l.file, kHydraulic)) << l.file;
}

TEST(LiveParameters, RefusesWithTheFilesOwnSentence) {
  const LiveParameters live(load_controller_config(kHydraulic));
  EXPECT_EQ(refusal(live, "controller.pid.lift.Pgain", "abc"),
            file_sentence("lift: {Pgain: 15,", "lift: {Pgain: abc,", "controller.pid.lift.Pgain"));
  EXPECT_EQ(refusal(live, "controller.pid.lift.maxerrorI", "-1"),
            file_sentence("lift: {Pgain: 15,", "lift: {maxerrorI: -1, Pgain: 15,",
                          "controller.pid.lift.maxerrorI"));
  // Negative feedback only: a negative Pgain or Igain drives the axis away whatever its model
  // (the hydraulic lift has none to catch it).
  EXPECT_EQ(refusal(live, "controller.pid.lift.Pgain", "-5"),
            file_sentence("lift: {Pgain: 15,", "lift: {Pgain: -5,", "controller.pid.lift.Pgain"));
  EXPECT_NE(refusal(live, "controller.pid.lift.Igain", "-0.1")
                .find("(a negative Igain feeds the error back with the wrong sign"),
            std::string::npos);
  EXPECT_EQ(refusal(live, "controller.feedforward", "2"),
            file_sentence("controller:\n", "controller:\n  feedforward: 2\n",
                          "controller.feedforward"));
  EXPECT_EQ(refusal(live, "controller.pid.reach.maxoutput", "2"),
            file_sentence("reach: {Pgain: 17,", "reach: {maxoutput: 2, Pgain: 17,",
                          "controller.pid.reach"));
  // A following error's rules: > 0, and the one at rest no larger than the one at speed.
  EXPECT_EQ(refusal(live, "safety.following_error.lift", "0"),
            "safety.following_error.lift: expected a positive number, found '0'");
  EXPECT_NE(refusal(live, "safety.min_following_error.lift", "5").find(kFollowingErrorOrder),
            std::string::npos);
  // Unknown names get the nearest one.
  EXPECT_EQ(refusal(live, "controller.pid.lift.Pgian", "1"),
            "unknown parameter 'controller.pid.lift.Pgian' (did you mean "
            "'controller.pid.lift.Pgain'?) (jointctl param list names them)");
  // Limits may come down, not above what the drives' ramps were set for at boot.
  EXPECT_NE(refusal(live, "joints.lift.limits.velocity", "100").find("the value jointd started with"),
            std::string::npos);
  // A gain the book's model calls unstable is refused as start-up refuses the file.
  EXPECT_NE(refusal(live, "controller.pid.lift.Pgain", "1e6").find("the loop oscillates"),
            std::string::npos);
  std::string why;
  const std::optional<ParamChange> ok = live.prepare("controller.pid.lift.Pgain", "20", why);
  ASSERT_TRUE(ok) << why;
  EXPECT_EQ(ok->previous, 15);
  EXPECT_EQ(ok->value, 20);
  EXPECT_EQ(ok->values.pid[0].pgain, 20);
}

// The controller on the hydraulic rig, through jointd's parameter port.
struct Rig {
  Arm arm{"hydraulic2"};
  ParameterPort port{arm.controller};
  std::vector<CommandAck> acks;
  std::uint64_t id = 1000;

  void cycle() {
    arm.controller.cycle(arm.rig.now_ns());
    arm.rig.step(arm.controller.period());
    CommandAck a;
    while (port.pop_ack(a)) acks.push_back(a);
    Event e;
    while (port.pop_event(e)) arm.events.push_back(e);
  }
  // set_parameter, then cycles until its ack; the refusal at once has its sentence in why.
  CommandAck set(const std::string& name, const std::string& v, std::string& why) {
    const std::uint64_t my = ++id;
    why.clear();
    if (auto r = port.set_parameter(my, name, v, why)) return *r;
    for (int k = 0; k < 10; ++k) {
      cycle();
      for (const CommandAck& a : acks)
        if (a.id == my) return a;
    }
    ADD_FAILURE() << "no ack for set " << name;
    return {};
  }
};

bool same(const Tunables& a, const Tunables& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(LiveParameters, AppliesBetweenTwoCyclesAndRefusesLimitsWhileMoving) {
  Rig r;
  ASSERT_TRUE(r.arm.boot());
  ASSERT_TRUE(r.arm.enable());
  ParamList list;
  ASSERT_TRUE(r.port.parameters(list));
  EXPECT_EQ(list.version, 0u);
  std::string why;
  CommandAck a = r.set("controller.pid.lift.Pgain", "20", why);
  ASSERT_TRUE(a.accepted()) << why << describe(a, r.port.info());
  EXPECT_EQ(r.arm.controller.config().pid[0].pgain, 20);
  ASSERT_TRUE(r.port.parameters(list));
  EXPECT_EQ(list.version, 1u);
  const auto entry = std::find_if(list.entries.begin(), list.entries.end(), [](const ParamEntry& e) {
    return e.name == "controller.pid.lift.Pgain";
  });
  ASSERT_NE(entry, list.entries.end());
  EXPECT_EQ(entry->value, 20);
  const auto changed = std::find_if(r.arm.events.begin(), r.arm.events.end(), [](const Event& e) {
    return e.kind == EventKind::kParamChanged;
  });
  ASSERT_NE(changed, r.arm.events.end());
  EXPECT_EQ(describe(*changed, r.port.info()),
            "parameter controller.pid.lift.Pgain 15 -> 20 (command " + std::to_string(a.id) + ")");

  // A bad value: refused with its sentence, nothing changed (the loop's set and the list).
  const Tunables before = tunables_of(r.arm.controller.config());
  a = r.set("controller.pid.lift.Pgain", "fast", why);
  EXPECT_EQ(a.code, AckCode::kInvalidParameter);
  EXPECT_EQ(why, "controller.pid.lift.Pgain: expected a number, found 'fast'");
  a = r.set("controller.feedforward", "true", why);
  EXPECT_EQ(a.code, AckCode::kInvalidParameter);
  for (int k = 0; k < 3; ++k) r.cycle();
  EXPECT_TRUE(same(before, tunables_of(r.arm.controller.config())));
  EXPECT_FALSE(r.port.parameters(list));  // no new list: nothing changed

  // While moving: a limit is refused (the motion was planned with it), a gain is taken.
  Command move = r.arm.move_to(VectorJ::Constant(2, 0.05), 0.6);
  ASSERT_TRUE(r.arm.send(move).accepted());
  ASSERT_EQ(r.arm.controller.status().motion, MotionState::kMoving);
  a = r.set("safety.following_error.lift", "0.02", why);
  EXPECT_EQ(a.code, AckCode::kMoving);
  EXPECT_EQ(describe(a, r.port.info()),
            "safety.following_error.lift may change only at rest (the motion under way was "
            "planned and is supervised with the old value): stop first");
  EXPECT_EQ(r.arm.controller.config().supervisor.following_error[0], before.following_error[0]);
  a = r.set("controller.pid.reach.Pgain", "18", why);
  EXPECT_TRUE(a.accepted()) << why;
  ASSERT_TRUE(r.arm.run_until(
      [&] { return r.arm.controller.status().motion == MotionState::kIdle; }, 5000));
  a = r.set("safety.following_error.lift", "0.02", why);
  EXPECT_TRUE(a.accepted()) << why;
  EXPECT_EQ(r.arm.controller.config().supervisor.following_error[0], 0.02);
}

}  // namespace
}  // namespace jointd::daemon
