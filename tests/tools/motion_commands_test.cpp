// tools/motion_commands: `jointctl jog` against jointd on its in-process rig (the default PUMA
// 560, a DDS domain of its own): the jog keeps the arm jogging while jointctl renews it, Ctrl-C
// (SIGINT) or --duration sends stop, the stop is acked, exit 0, and the arm comes to rest; a
// refused jog is printed and exits 1. Every wait is for a fact (an ack line, a status).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config/robot_loader.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "tests/daemon/dds/fake_port.hpp"
#include "tests/support/loop_priority.hpp"
#include "tests/support/subprocess.hpp"
#include "tools/dds_client.hpp"
#include "tools/json.hpp"

namespace jointd::test {
namespace {

using tools::Clock;

Clock::time_point in(double s) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

json::Value parse(const std::string& line) {
  auto v = json::parse(line, nullptr);
  return v ? *v : json::Value();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0, nl;
  while ((nl = text.find('\n', start)) != std::string::npos) {
    if (nl > start) lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

struct JogFixture : ::testing::Test {
  int domain = unique_domain();
  Subprocess jointd;
  std::unique_ptr<tools::DdsClient> client;

  void SetUp() override {
    ASSERT_TRUE(jointd.start({std::string(JOINTD_PATH), "--dds-domain", std::to_string(domain),
                              "--rt-priority", test::kLoopPriority, "--duration", "300"}, jointd::test::Stdout::kInherit));
    ASSERT_TRUE(jointd.wait_for_stderr("real-time thread", 30)) << jointd.err();
    dds::ParticipantOptions o;
    o.domain_id = domain;
    o.controller = "puma560";  // jointd's name: the partition of its topics
    client = std::make_unique<tools::DdsClient>(o);
  }
  void TearDown() override {
    client.reset();
    kill(jointd.pid(), SIGTERM);
    EXPECT_EQ(jointd.wait_exit(20), 0) << jointd.err();
  }
  Subprocess jointctl(std::vector<std::string> words) const {
    words.push_back("--dds-domain");
    words.push_back(std::to_string(domain));
    words.push_back("--timeout");
    words.push_back("10");
    return Subprocess(JOINTCTL_PATH, words);
  }
  // The next status that satisfies `ok`, within `seconds`.
  std::optional<jointd_msgs::Status> status_where(
      const std::function<bool(const jointd_msgs::Status&)>& ok, double seconds) {
    const auto deadline = in(seconds);
    jointd_msgs::Status s;
    while (client->next_status(s, deadline))
      if (ok(s)) return s;
    return std::nullopt;
  }
  static bool at_rest(const jointd_msgs::Status& s) {
    if (s.motion() != static_cast<std::uint8_t>(protocol::MotionState::kIdle)) return false;
    for (const auto& j : s.joints())
      if (std::abs(j.velocity()) > 1e-3) return false;
    return true;
  }
  void enable() {
    Subprocess p = jointctl({"enable"});
    const auto r = p.finish("", std::chrono::seconds(30));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    ASSERT_TRUE(status_where(
        [](const jointd_msgs::Status& s) {
          return s.state() == static_cast<std::uint8_t>(protocol::ControllerState::kActive);
        },
        20));
  }
};

TEST_F(JogFixture, JogRunsWhileRenewedAndCtrlCStopsTheArm) {
  enable();
  Subprocess jog = jointctl({"jog", "--velocities", "0.3,0,0,0,0,0", "--speed-scale", "0.5"});
  const std::optional<std::string> first = jog.read_line(std::chrono::seconds(30));
  ASSERT_TRUE(first);
  EXPECT_TRUE(parse(*first)["accepted"].get<bool>()) << *first;

  // Jogging, joint 1 near its 0.3 rad/s (the measured velocity wobbles around it), for 1.5 s
  // of the loop's clock: many times the controller's renewal timeout (0.2 s), so the renewals
  // are what keeps it going.
  const auto jogging = [](const jointd_msgs::Status& s) {
    return s.motion() == static_cast<std::uint8_t>(protocol::MotionState::kJogging) &&
           std::abs(s.joints()[0].velocity() - 0.3) < 0.1;
  };
  const std::optional<jointd_msgs::Status> reached = status_where(jogging, 10);
  ASSERT_TRUE(reached) << "never jogging at 0.3 rad/s";
  std::int64_t seen = reached->stamp_ns();
  while (seen - reached->stamp_ns() < 1'500'000'000) {
    jointd_msgs::Status s;
    ASSERT_TRUE(client->next_status(s, in(5)));
    ASSERT_TRUE(jogging(s)) << "the jog ended after " << (s.stamp_ns() - reached->stamp_ns()) * 1e-9
                            << " s: motion " << int(s.motion()) << ", joint 1 velocity "
                            << s.joints()[0].velocity();
    seen = s.stamp_ns();
  }

  jog.send_signal(SIGINT);
  const auto r = jog.finish("", std::chrono::seconds(20));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_EQ(out.size(), 1u) << r.out;  // the stop's ack (the jog's was read above)
  json::Value stop = parse(out[0]);
  EXPECT_TRUE(stop["accepted"].get<bool>()) << out[0];
  EXPECT_NE(stop["id"].get<double>(), parse(*first)["id"].get<double>());
  EXPECT_TRUE(status_where(at_rest, 10)) << "the arm did not come to rest";
}

// jog --cartesian: the tool point moves along the twist (forward kinematics of the joint
// positions jointd reports before and after), then --duration's stop brings the arm to rest.
TEST_F(JogFixture, CartesianJogMovesTheToolAlongItsTwist) {
  enable();
  Subprocess move = jointctl({"move", "--positions", "0.2,-0.5,0.6,0.1,0.7,0.2", "--wait"});
  const auto moved = move.finish("", std::chrono::seconds(60));
  ASSERT_EQ(moved.exit_code, 0) << moved.out << moved.err;
  const kin::Model m =
      config::load_robot_model(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml");
  kin::Data data(m);
  const auto tool_point = [&](const jointd_msgs::Status& s) {
    VectorJ q(m.nq);
    for (int j = 0; j < m.nq; ++j) q[j] = s.joints()[static_cast<std::size_t>(j)].position();
    return kin::tool_pose(m, data, q).p;
  };
  const std::optional<jointd_msgs::Status> before = status_where(at_rest, 20);
  ASSERT_TRUE(before);
  Subprocess jog = jointctl({"jog", "--cartesian", "0.05,0,-0.02", "--duration", "1"});
  const auto r = jog.finish("", std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;  // the jog's ack and the stop's
  EXPECT_TRUE(parse(out[0])["accepted"].get<bool>()) << out[0];
  const std::optional<jointd_msgs::Status> after = status_where(at_rest, 20);
  ASSERT_TRUE(after) << "the arm did not come to rest";
  const Eigen::Vector3d d = tool_point(*after) - tool_point(*before);
  const Eigen::Vector3d want = Eigen::Vector3d(0.05, 0, -0.02).normalized();
  std::printf("[figure] jointctl jog --cartesian 0.05,0,-0.02 for 1 s: moved %.1f mm, %.2f deg "
              "off the twist's direction\n",
              d.norm() * 1e3, std::acos(std::min(1.0, d.normalized().dot(want))) * 180 / M_PI);
  EXPECT_GT(d.norm(), 0.03);  // 1 s at 0.054 m/s, less the ramps and the renewal's edges
  EXPECT_LT(d.norm(), 0.07);
  EXPECT_GT(d.normalized().dot(want), std::cos(1.0 * M_PI / 180));
}

// move --wait while another client stops the arm: the move ends short of its target, and the
// waiting jointctl says so (motion_stopped) and exits 1 instead of waiting for ever.
TEST_F(JogFixture, MoveWaitEndsWhenAnotherClientStopsTheArm) {
  enable();
  Subprocess move = jointctl({"move", "--positions", "1.0,-0.8,1.2,0.6,0.9,1.0", "--speed-scale",
                              "0.2", "--wait"});
  const std::optional<std::string> ack = move.read_line(std::chrono::seconds(30));
  ASSERT_TRUE(ack);
  EXPECT_TRUE(parse(*ack)["accepted"].get<bool>()) << *ack;
  ASSERT_TRUE(status_where(
      [](const jointd_msgs::Status& s) {
        return s.motion() == static_cast<std::uint8_t>(protocol::MotionState::kMoving);
      },
      10));
  Subprocess stop = jointctl({"stop"});
  EXPECT_EQ(stop.finish("", std::chrono::seconds(30)).exit_code, 0);
  const auto r = move.finish("", std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_EQ(out.size(), 1u) << r.out;  // the end (the ack was read above)
  const json::Value end = parse(out[0]);
  EXPECT_FALSE(end["finished"].get<bool>()) << out[0];
  EXPECT_TRUE(end["stopped"].get<bool>()) << out[0];
  EXPECT_EQ(end["error"].get<std::string>(), "stopped before its target");
  EXPECT_EQ(end["positions"].size(), 6u);
}

TEST_F(JogFixture, DurationStopsByItselfAndARefusedJogExits1) {
  Subprocess refused = jointctl({"jog", "--velocities", "0.1,0,0,0,0,0"});  // inactive
  const auto no = refused.finish("", std::chrono::seconds(30));
  EXPECT_EQ(no.exit_code, 1) << no.out << no.err;
  ASSERT_EQ(lines_of(no.out).size(), 1u) << no.out;
  EXPECT_EQ(parse(lines_of(no.out)[0])["reason"].get<std::string>(),
            "jog is not possible in state inactive (enable it first: jointctl enable)");

  enable();
  Subprocess jog = jointctl({"jog", "--velocities", "0,-0.2,0,0,0,0", "--duration", "0.5"});
  const auto r = jog.finish("", std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;  // the jog's ack, the stop's ack
  EXPECT_TRUE(parse(out[0])["accepted"].get<bool>()) << out[0];
  EXPECT_TRUE(parse(out[1])["accepted"].get<bool>()) << out[1];
  EXPECT_TRUE(status_where(at_rest, 10)) << "the arm did not come to rest";
}

TEST(JointctlJog, UsageErrorsNameTheOption) {
  const auto usage = [](std::vector<std::string> words) {
    Subprocess p(JOINTCTL_PATH, words);
    const auto r = p.finish("", std::chrono::seconds(10));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    return r.err;
  };
  EXPECT_NE(usage({"jog", "--velocities", "0.1", "--renew-period", "0"})
                .find("--renew-period: expected seconds in (0, 1], found 0"),
            std::string::npos);
  EXPECT_NE(usage({"jog", "--velocities", "0.1", "--duration", "-1"})
                .find("--duration: expected seconds > 0, found -1"),
            std::string::npos);
}

}  // namespace
}  // namespace jointd::test
