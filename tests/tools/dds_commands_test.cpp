// jointctl's DDS subcommands (status, events, enable, move, jog, ...) run in process against a
// stand-in jointd in another process (dds_bridge_helper: a DdsBridge on a fake controller).
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <thread>

#include "daemon/dds/bridge.hpp"
#include "tests/daemon/dds/fake_port.hpp"
#include "tests/tools/command_runner.hpp"
#include "tests/support/subprocess.hpp"
#include "cli/args.hpp"
#include "tools/commands.hpp"

namespace jointd::test {
namespace {

// One stand-in daemon per helper flag set, started on first use, on a domain of its own.
struct Daemon {
  int domain = unique_domain();
  std::unique_ptr<Subprocess> process;
  explicit Daemon(std::vector<std::string> flags) {
    std::vector<std::string> words{std::to_string(domain)};
    for (std::string& f : flags) words.push_back(std::move(f));
    process = std::make_unique<Subprocess>(DDS_BRIDGE_HELPER_PATH, words);
    EXPECT_EQ(process->read_line(std::chrono::seconds(10)), std::optional<std::string>("ready"));
  }
  std::vector<std::string> with(std::vector<std::string> words) const {
    words.push_back("--dds-domain");
    words.push_back(std::to_string(domain));
    return words;
  }
};

Daemon& daemon_accepting() {
  static Daemon d({});
  return d;
}

TEST(JointctlDds, StatusPrintsStateNamesAndJointNames) {
  const Daemon& d = daemon_accepting();
  CommandOutput r = run_command(tools::run_status, d.with({"--count", "2"}), "");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(r.lines.size(), 2u) << r.raw;
  json::Value s = r.lines[1];
  EXPECT_EQ(s["state"].get<std::string>(), "active");
  EXPECT_EQ(s["motion"].get<std::string>(), "moving");
  EXPECT_EQ(s["fault"].get<std::string>(), "none");
  ASSERT_EQ(s["joints"].size(), 3u);
  EXPECT_EQ(s["joints"][0]["name"].get<std::string>(), "waist");
  EXPECT_EQ(s["joints"][2]["name"].get<std::string>(), "elbow");
  EXPECT_DOUBLE_EQ(s["joints"][2]["position"].get<double>(), numbered_status(0).joints[2].position);
  EXPECT_EQ(s["motors"][1]["name"].get<std::string>(), "m_shoulder");
  EXPECT_EQ(s["motors"][1]["drive_state"].get<std::string>(), "operation enabled");
  EXPECT_GT(s["sequence"].get<double>(), r.lines[0]["sequence"].get<double>());
}

TEST(JointctlDds, EnablePrintsTheAck) {
  CommandOutput r = run_command(tools::run_enable, daemon_accepting().with({}), "");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_TRUE(r.lines[0]["accepted"].get<bool>());
  EXPECT_EQ(r.lines[0]["code"].get<std::string>(), "accepted");
  EXPECT_EQ(r.lines[0]["reason"].get<std::string>(), "accepted");
  EXPECT_FALSE(r.lines[0].contains("error")) << "accepted: no error";
  EXPECT_GT(r.lines[0]["id"].get<double>(), 0);
}

TEST(JointctlDds, MoveOutsideTheLimitsIsRefusedWithTheReason) {
  CommandOutput r =
      run_command(tools::run_move, daemon_accepting().with({"--positions", "0,0,3"}), "");
  EXPECT_EQ(r.code, 1) << r.err;
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_FALSE(r.lines[0]["accepted"].get<bool>());
  EXPECT_EQ(r.lines[0]["code"].get<std::string>(), "outside_limits");
  EXPECT_EQ(r.lines[0]["reason"].get<std::string>(),
            "joint 3 (elbow): target position 3 outside [-2.5, 2.5]");
  // The one error shape of every command: the sentence under "error"; joints numbered from 1.
  EXPECT_EQ(r.lines[0]["error"].get<std::string>(), r.lines[0]["reason"].get<std::string>());
  EXPECT_EQ(r.lines[0]["joint"].get<double>(), 3);
}

TEST(JointctlDds, JogWithTheWrongCountIsRefused) {
  CommandOutput r =
      run_command(tools::run_jog, daemon_accepting().with({"--velocities", "0.1"}), "");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_EQ(r.lines[0]["reason"].get<std::string>(),
            "jog velocities: expected 3 values (one per joint), got 1");
}

TEST(JointctlDds, MoveWaitPrintsTheFinalPositionsAndEventsHaveTheFinish) {
  const Daemon& d = daemon_accepting();
  CommandOutput r =
      run_command(tools::run_move,
                  d.with({"--positions", "0.5,0.25,-0.5", "--waypoint", "0.1,0.1,0.1", "--waypoint",
                          "0.2,0.2,0.2", "--speed-scale", "0.5", "--sync", "phase", "--wait"}),
                  "");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(r.lines.size(), 2u) << r.raw;
  EXPECT_TRUE(r.lines[0]["accepted"].get<bool>());
  const double id = r.lines[0]["id"].get<double>();
  EXPECT_EQ(r.lines[1]["id"].get<double>(), id);
  EXPECT_TRUE(r.lines[1]["finished"].get<bool>());
  EXPECT_EQ(numbers(r.lines[1]["positions"]), (std::vector<double>{0.5, 0.25, -0.5}));

  CommandOutput ev = run_command(tools::run_events, d.with({}), "");
  ASSERT_EQ(ev.code, 0) << ev.err;
  bool seen = false;
  for (json::Value e : ev.lines)
    seen |= e["kind"].get<std::string>() == "motion_finished" && e["command_id"].get<double>() == id;
  EXPECT_TRUE(seen) << ev.raw;
}

TEST(JointctlDds, MoveWaitReportsAFault) {
  Daemon faulty({"--fault-on-move"});
  CommandOutput r =
      run_command(tools::run_move, faulty.with({"--positions", "0.1,0.1,0.1", "--wait"}), "");
  EXPECT_EQ(r.code, 1) << r.err;
  ASSERT_EQ(r.lines.size(), 2u) << r.raw;
  EXPECT_TRUE(r.lines[0]["accepted"].get<bool>());
  EXPECT_FALSE(r.lines[1]["finished"].get<bool>());
  EXPECT_EQ(r.lines[1]["fault"].get<std::string>(), "following_error");
  EXPECT_EQ(r.lines[1]["reason"].get<std::string>(), "fault following_error on joint 2 (shoulder): 0.05");
  EXPECT_EQ(r.lines[1]["error"].get<std::string>(), r.lines[1]["reason"].get<std::string>());
}

TEST(JointctlDds, NoDaemonIsExit2WithAClearMessage) {
  const std::string domain = std::to_string(unique_domain());
  CommandOutput r =
      run_command(tools::run_status, {"--dds-domain", domain, "--timeout", "0.5"}, "");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no jointd on DDS domain " + domain + " answered within 0.5 s"),
            std::string::npos)
      << r.err;
  CommandOutput m = run_command(
      tools::run_move, {"--positions", "0,0,0", "--dds-domain", domain, "--timeout", "0.5"}, "");
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.err.find("no jointd on DDS domain " + domain), std::string::npos) << m.err;
}

// Each subcommand sends its kind with what the command line gave, intact (a bridge in this
// process, on a fake controller that records what reached submit()).
// A bridge in this process over a FakePort that accepts everything: jointctl's commands, run
// against it, arrive at the port as the controller would take them.
struct AcceptingBridge : ::testing::Test {
  FakePort port;
  dds::BridgeOptions o = [] {
    dds::BridgeOptions b;
    b.participant.domain_id = unique_domain();
    b.participant.participant_id = 0;  // low, so clients created late in this process find it
    return b;
  }();
  std::unique_ptr<dds::DdsBridge> bridge;
  void SetUp() override {
    accept_everything(port);
    bridge = std::make_unique<dds::DdsBridge>(port, o);
    bridge->start();
  }
  // Runs a jointctl command against the bridge; it must exit 0.
  void run(tools::CommandFn fn, std::vector<std::string> words) {
    words.push_back("--dds-domain");
    words.push_back(std::to_string(o.participant.domain_id));
    const CommandOutput r = run_command(fn, words, "");
    EXPECT_EQ(r.code, 0) << r.err << r.raw;
  }
};

TEST_F(AcceptingBridge, EachCommandReachesTheControllerAsTyped) {
  run(tools::run_enable, {});
  run(tools::run_disable, {});
  run(tools::run_stop, {});
  run(tools::run_quick_stop, {});
  run(tools::run_reset_fault, {});
  // jog renews itself until --duration, then stops: jog, its renewals (the same command), stop.
  run(tools::run_jog,
      {"--velocities", "0.1,-0.2,0.3", "--speed-scale", "0.5", "--duration", "0.15"});
  run(tools::run_move, {"--positions", "0.5,0.25,-0.5", "--waypoint", "0.1,0.2,0.3", "--sync",
                        "none", "--speed-scale", "0.25"});
  std::vector<protocol::Command> got = port.submitted();
  ASSERT_GE(got.size(), 9u);
  using K = protocol::CommandKind;
  const K kinds[] = {K::kEnable, K::kDisable, K::kStop, K::kQuickStop, K::kResetFault, K::kJog};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(got[i].kind, kinds[i]) << i;
  std::size_t jogs = 0;
  for (std::size_t i = 5; i < got.size() && got[i].kind == K::kJog; ++i) {
    EXPECT_EQ(got[i].dofs, 3);
    EXPECT_EQ(got[i].velocities[1], -0.2);
    EXPECT_EQ(got[i].speed_scale, 0.5);
    ++jogs;
  }
  EXPECT_GE(jogs, 2u) << "0.15 s of jogging renews the jog every 0.05 s";
  ASSERT_EQ(got.size(), 5 + jogs + 2);
  EXPECT_EQ(got[5 + jogs].kind, K::kStop);
  const protocol::Command& move = got.back();
  EXPECT_EQ(move.kind, K::kMoveJoints);
  EXPECT_EQ(move.positions[2], -0.5);
  EXPECT_EQ(move.speed_scale, 0.25);
  EXPECT_EQ(move.synchronization, protocol::SyncMode::kNone);
  ASSERT_EQ(move.waypoint_count, 1);
  EXPECT_EQ(move.waypoints[0][1], 0.2);
  std::set<std::uint64_t> ids;
  for (const protocol::Command& c : got) ids.insert(c.id);
  EXPECT_EQ(ids.size(), got.size()) << "every command gets a fresh id";
}

// The usage error a command's arguments give ("no usage error" if none).
std::string usage(tools::CommandFn fn, std::vector<std::string> words) {
  try {
    run_command(fn, std::move(words), "");
  } catch (const cli::UsageError& e) {
    return std::string(e.what());
  }
  return std::string("no usage error");
}

// move-linear and move-circular travel over DDS with every field of their target.
TEST_F(AcceptingBridge, CartesianCommandsReachTheControllerAsTyped) {
  run(tools::run_move_linear, {"--xyz", "0.4,-0.1,0.25", "--rpy", "0.1,0.2,0.3", "--speed",
                               "0.2", "--speed-scale", "0.5"});
  run(tools::run_move_circular, {"--via", "0.5,0.1,0.2", "--xyz", "0.4,0.2,0.2", "--trapezoid"});
  run(tools::run_move_circular,
      {"--centre", "0.4,0,0.2", "--angle", "1.5", "--axis", "0,0,-1", "--follow-path"});
  run(tools::run_move_linear, {"--xyz", "0,0,0.05", "--frame", "tool", "--blend", "0.02"});
  run(tools::run_jog, {"--cartesian", "0.1,-0.05,0,0,0,0.3", "--frame", "tool", "--duration",
                       "0.1", "--speed-scale", "0.5"});
  const std::vector<protocol::Command> got = port.submitted();
  ASSERT_GE(got.size(), 6u);  // the jog's renewals, as many as 0.1 s held, then its stop
  using K = protocol::CommandKind;
  EXPECT_EQ(got[3].kind, K::kMoveLinear);
  EXPECT_EQ(got[3].cartesian.frame, protocol::CartesianFrame::kTool);
  EXPECT_EQ(got[3].cartesian.blend_radius, 0.02);
  EXPECT_EQ(got[0].cartesian.frame, protocol::CartesianFrame::kBase);
  EXPECT_EQ(got[4].kind, K::kJogCartesian);
  EXPECT_EQ(got[4].cartesian.twist, (std::array<double, 6>{0.1, -0.05, 0, 0, 0, 0.3}));
  EXPECT_EQ(got[4].cartesian.frame, protocol::CartesianFrame::kTool);
  EXPECT_EQ(got[4].speed_scale, 0.5);
  EXPECT_EQ(got.back().kind, K::kStop);
  for (std::size_t k = 4; k + 1 < got.size(); ++k) EXPECT_EQ(got[k].cartesian, got[4].cartesian);
  EXPECT_EQ(got[0].kind, K::kMoveLinear);
  EXPECT_EQ(got[0].cartesian.xyz, (std::array<double, 3>{0.4, -0.1, 0.25}));
  EXPECT_TRUE(got[0].cartesian.has_rpy);
  EXPECT_EQ(got[0].cartesian.rpy[2], 0.3);
  EXPECT_EQ(got[0].cartesian.max_speed, 0.2);
  EXPECT_EQ(got[0].speed_scale, 0.5);
  EXPECT_EQ(got[1].kind, K::kMoveCircular);
  EXPECT_TRUE(got[1].cartesian.has_via);
  EXPECT_EQ(got[1].cartesian.via[1], 0.1);
  EXPECT_TRUE(got[1].cartesian.trapezoid);
  EXPECT_FALSE(got[1].cartesian.has_rpy);
  EXPECT_TRUE(got[2].cartesian.has_centre);
  EXPECT_EQ(got[2].cartesian.angle, 1.5);
  EXPECT_EQ(got[2].cartesian.axis[2], -1.0);
  EXPECT_TRUE(got[2].cartesian.orientation_follows_path);
}

TEST(JointctlDds, CartesianUsageErrorsNameTheOption) {
  EXPECT_EQ(usage(tools::run_move_linear, {}), "missing --xyz (required)");
  EXPECT_EQ(usage(tools::run_move_linear, {"--xyz", "0.4,0.1"}),
            "--xyz: expected 3 values X,Y,Z, found 2 in '0.4,0.1'");
  EXPECT_EQ(usage(tools::run_move_linear, {"--xyz", "0.4,0.1,0", "--rpy", "0,nan,0"}),
            "--rpy: value 2 is not a finite number in '0,nan,0'");
  EXPECT_EQ(usage(tools::run_move_circular, {"--xyz", "0.4,0.1,0"}),
            "give either --via X,Y,Z with --xyz X,Y,Z, or --centre X,Y,Z with --angle A");
  EXPECT_EQ(usage(tools::run_move_circular, {"--centre", "0.4,0.1,0"}),
            "--centre needs --angle A (radians about --axis)");
  EXPECT_EQ(usage(tools::run_move_circular, {"--via", "0.4,0.1,0"}),
            "--via needs the arc's end point --xyz X,Y,Z");
  EXPECT_EQ(usage(tools::run_move_linear, {"--xyz", "0.4,0.1,0", "--frame", "world"}),
            "--frame: expected base or tool, found 'world'");
  EXPECT_EQ(usage(tools::run_jog, {"--cartesian", "0.1,0"}),
            "--cartesian: expected vx,vy,vz (m/s) or vx,vy,vz,wx,wy,wz (m/s, rad/s), found '0.1,0'");
  EXPECT_EQ(usage(tools::run_jog, {"--cartesian", "0.1,0,0", "--velocities", "1,2,3"}),
            "give either --velocities v1,v2,... (joints) or --cartesian vx,vy,vz[,wx,wy,wz] (the "
            "tool)");
  EXPECT_EQ(usage(tools::run_jog, {"--velocities", "1,2,3", "--frame", "tool"}),
            "--frame goes with --cartesian");
}

// events --follow keeps printing: once it printed a first move's finish (the topic keeps its
// history, so that one comes either way), a second move's finish shows up as it happens.
TEST(JointctlDds, EventsFollowPrintsNewEvents) {
  const Daemon& d = daemon_accepting();
  const auto move = [&] {
    CommandOutput m = run_command(tools::run_move, d.with({"--positions", "0.3,0.3,0.3"}), "");
    EXPECT_EQ(m.code, 0) << m.err;
    EXPECT_EQ(m.lines.size(), 1u);
    return m.lines.empty() ? std::string("none")
                           : "\"command_id\":" + json::dump(m.lines[0]["id"]);
  };
  const std::string first = move();
  Subprocess follow(JOINTCTL_PATH, d.with({"events", "--follow"}));
  const auto finished = [&](const std::string& wanted) {
    for (int i = 0; i < 200; ++i) {
      const std::string line = follow.read_line(std::chrono::seconds(3)).value_or("");
      if (line.empty()) return false;
      if (line.find("\"motion_finished\"") != std::string::npos &&
          line.find(wanted) != std::string::npos)
        return true;
    }
    return false;
  };
  ASSERT_TRUE(finished(first)) << "no motion_finished with " << first;
  const std::string second = move();
  EXPECT_TRUE(finished(second)) << "no motion_finished with " << second;
}

// The built program: what the shell sees (exit status, stderr) when nobody answers and on a typo.
TEST(JointctlDds, ProgramExitsWith2AndSaysWhy) {
  const std::string domain = std::to_string(unique_domain());
  Subprocess none(JOINTCTL_PATH, {"enable", "--dds-domain", domain, "--timeout", "0.3"});
  const auto r = none.finish("", std::chrono::seconds(10));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "jointctl enable: no jointd on DDS domain " + domain + " answered within 0.3 s\n");
  EXPECT_EQ(r.out, "");
  Subprocess typo(JOINTCTL_PATH, {"move", "--position", "0,0,0"});
  const auto t = typo.finish("", std::chrono::seconds(10));
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("did you mean '--positions'"), std::string::npos) << t.err;
}

TEST(JointctlDds, UsageErrorsNameTheProblem) {
  EXPECT_EQ(usage(tools::run_move, {"--positions", "0,x,0"}),
            "--positions: value 2 is not a finite number in '0,x,0'");
  EXPECT_EQ(usage(tools::run_move, {"--positions", "0,0,0", "--sync", "fast"}),
            "--sync: expected time, phase or none, found 'fast'");
  EXPECT_EQ(usage(tools::run_move, {"--positions", "0,0,0", "--waypoint", "1,1"}),
            "--waypoint 1: 2 values, --positions has 3");
  EXPECT_EQ(usage(tools::run_move, {"--positions", "0,0,0,0,0,0,0,0,0"}),
            "--positions: more than 8 values");
  EXPECT_EQ(usage(tools::run_move, {}), "missing --positions (required)");
  EXPECT_EQ(usage(tools::run_status, {"--dds-domain", "300"}),
            "--dds-domain: expected an integer in 0..232, found 300");
  EXPECT_EQ(usage(tools::run_status, {"--count", "1.5"}),
            "--count: expected a whole number >= 0 (0 with --watch: until stopped)");
  EXPECT_EQ(usage(tools::run_enable, {"--positions", "1"}).substr(0, 28),
            "unknown option '--positions'");
}

}  // namespace
}  // namespace jointd::test
