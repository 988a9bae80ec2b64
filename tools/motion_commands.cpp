// jointctl enable | disable | stop | quick-stop | reset-fault | home | move | move-linear |
// move-circular | jog: one command to the
// daemon over DDS (jointd/command), its ack printed as JSON; `move --wait` also waits for the
// motion to finish (or a fault) and prints the final joint positions; `jog` renews its command
// until Ctrl-C or --duration, then sends stop and prints that ack too.
// Exit status: 0 accepted (and finished), 1 refused or faulted, 2 usage error or no answer.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iostream>
#include <thread>
#include <vector>

#include "cli/interrupt.hpp"
#include "protocol/command.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/event.hpp"
#include "tools/commands.hpp"
#include "tools/dds_json.hpp"

namespace jointd::tools {

namespace {

using protocol::CommandKind;

// "0.1,-0.2,1e-3" -> numbers; at most kMaxJoints.
protocol::JointArray parse_list(std::string_view option, const std::string& text, int& count) {
  protocol::JointArray a{};
  count = 0;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    std::string_view item(text.data() + start,
                          (comma == std::string::npos ? text.size() : comma) - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item.starts_with('+')) item.remove_prefix(1);
    double d = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), d);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(d))
      throw cli::UsageError(std::string(option) + ": value " + std::to_string(count + 1) +
                       " is not a finite number in '" + text + "'");
    if (count == kMaxJoints)
      throw cli::UsageError(std::string(option) + ": more than " + std::to_string(kMaxJoints) +
                       " values");
    a[static_cast<std::size_t>(count++)] = d;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return a;
}

protocol::SyncMode parse_sync(const std::string& s) {
  if (s == "time") return protocol::SyncMode::kTime;
  if (s == "phase") return protocol::SyncMode::kPhase;
  if (s == "none") return protocol::SyncMode::kNone;
  throw cli::UsageError("--sync: expected time, phase or none, found '" + s + "'");
}

json::Value positions_json(const jointd_msgs::Status& s) {
  json::Value a = json::Value::array();
  for (const auto& j : s.joints()) a.push_back(j.position());
  return a;
}

// Waits for the motion-finished event of `id`, a fault, or silence. Returns the exit status.
// The first snapshot taken at or after the loop time `stamp` (the positions when an event
// happened, not those of a sample still queued from before); `last` if none comes soon.
void snapshot_since(DdsClient& client, std::int64_t stamp, jointd_msgs::Status& last) {
  const auto deadline = Clock::now() + std::chrono::seconds(1);
  jointd_msgs::Status s;
  while (last.stamp_ns() < stamp && client.next_status(s, deadline)) last = s;
}

int wait_for_motion(DdsClient& client, const DdsCommandOptions& o, std::uint64_t id,
                    std::int64_t t0, jointd_msgs::Status last, std::ostream& out,
                    std::ostream& err) {
  const auto silence =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.timeout_s));
  auto last_heard = Clock::now();
  json::Value result = json::Value::object();
  result["id"] = id;
  for (;;) {
    jointd_msgs::Event e;
    while (client.next_event(e, Clock::now())) {
      const auto kind = static_cast<protocol::EventKind>(e.kind());
      if (kind == protocol::EventKind::kMotionFinished && e.command_id() == id) {
        snapshot_since(client, e.stamp_ns(), last);
        result["finished"] = true;
        result["positions"] = positions_json(last);
        out << json::dump(result) << '\n';
        return 0;
      }
      if (kind == protocol::EventKind::kMotionStopped && e.command_id() == id) {
        // A stop (from anyone) ended it short of its target: at rest, not finished.
        snapshot_since(client, e.stamp_ns(), last);
        result["finished"] = false;
        result["stopped"] = true;
        result["reason"] = "stopped before its target";
        result["error"] = "stopped before its target";  // the one error shape
        result["positions"] = positions_json(last);
        out << json::dump(result) << '\n';
        return 1;
      }
      if (kind == protocol::EventKind::kFault && e.stamp_ns() >= t0) {
        snapshot_since(client, e.stamp_ns(), last);
        result["finished"] = false;
        result["fault"] = protocol::to_string(static_cast<protocol::FaultKind>(e.fault()));
        result["reason"] = e.text();
        result["error"] = e.text();  // the one error shape (docs/jointctl.md)
        result["positions"] = positions_json(last);
        out << json::dump(result) << '\n';
        return 1;
      }
    }
    if (client.next_status(last, Clock::now() + std::chrono::milliseconds(50))) {
      last_heard = Clock::now();
      if (static_cast<protocol::ControllerState>(last.state()) ==
          protocol::ControllerState::kFault) {
        result["finished"] = false;
        result["fault"] = protocol::to_string(static_cast<protocol::FaultKind>(last.fault()));
        protocol::Event as_event;  // the same sentence the fault event carries
        as_event.kind = protocol::EventKind::kFault;
        as_event.fault = static_cast<protocol::FaultKind>(last.fault());
        as_event.joint = last.fault_joint();
        as_event.value = last.fault_value();
        static const protocol::ControllerInfo kNoNames;
        const std::string why =
            protocol::describe(as_event, client.info() ? *client.info() : kNoNames);
        result["reason"] = why;
        result["error"] = why;  // the one error shape (docs/jointctl.md)
        result["positions"] = positions_json(last);
        out << json::dump(result) << '\n';
        return 1;
      }
    } else if (Clock::now() - last_heard > silence) {
      err << "jointctl: jointd on DDS domain " << o.participant.domain_id
          << " stopped publishing status for " << o.timeout_s << " s while command " << id
          << " was moving\n";
      return 2;
    }
  }
}

// Sends `c` with a fresh id (written into it), waits for its ack and prints it as JSON; nullopt
// (said on err) when jointd does not answer within the timeout.
std::optional<jointd_msgs::CommandAck> send_and_print_ack(DdsClient& client, protocol::Command& c,
                                                          const DdsCommandOptions& o,
                                                          std::string_view name, std::ostream& out,
                                                          std::ostream& err) {
  c.id = fresh_command_id();
  client.send(dds::to_msg(c));
  std::optional<jointd_msgs::CommandAck> ack = client.wait_ack(c.id, o.deadline());
  if (!ack) {
    err << "jointctl " << name << ": jointd on DDS domain " << o.participant.domain_id
        << " did not answer " << protocol::to_string(c.kind) << " (command " << c.id << ") within "
        << o.timeout_s << " s\n";
    return std::nullopt;
  }
  out << json::dump(ack_json(*ack)) << '\n' << std::flush;
  return ack;
}

int send_command(protocol::Command c, DdsCommandOptions o, bool wait, std::string_view name,
                 std::ostream& out, std::ostream& err) {
  int status = 0;
  const std::unique_ptr<DdsClient> connected = connect(o, true, name, out, err, status);
  if (!connected) return status;
  DdsClient& client = *connected;
  if (!client.wait_ready_for_commands(o.deadline())) {
    err << "jointctl " << name << ": " << o.no_answer() << client.silence_hint() << '\n';
    return 2;
  }
  // The loop's clock now, so faults from before this command are not taken for its own.
  jointd_msgs::Status before;
  std::int64_t t0 = INT64_MIN;
  if (wait) {
    if (!client.next_status(before, o.deadline())) {
      err << "jointctl " << name << ": " << o.no_answer() << " (no status)\n";
      return 2;
    }
    t0 = before.stamp_ns();
  }
  const std::optional<jointd_msgs::CommandAck> ack =
      send_and_print_ack(client, c, o, name, out, err);
  if (!ack) return 2;
  if (!ack->accepted()) return 1;
  if (!wait) return 0;
  return wait_for_motion(client, o, c.id, t0, before, out, err);
}

// stop / quick-stop, an operator's stop: to the named controller, or — unnamed — to every
// controller answering, with no window first (docs/dds.md, "An operator's stop"). Only a
// command writer and an ack reader per controller (no info, status or events); each controller
// gets the command as soon as its endpoints have matched, and each ack is printed as it comes,
// unnamed with "controller": NAME. Named, done at its ack; unnamed, once every controller
// discovered has answered and the announcement window (kControllerWindow) is over, so every
// controller on the domain has announced itself. Exit 0 all accepted, 1 one refused, 2 one (or,
// unnamed, every one) silent.
int halt(CommandKind kind, std::string_view name, const DdsCommandOptions& o, std::ostream& out,
         std::ostream& err) {
  struct Target {
    std::unique_ptr<CommandChannel> channel;
    std::uint64_t id = 0;  // 0: not sent yet
    Clock::time_point sent;
    bool answered = false;
  };
  DdsClient client(o.participant, DdsClient::Deferred{});
  const bool named = o.controller.has_value();
  std::vector<Target> targets;
  const auto add = [&](const std::string& controller) {
    for (const Target& t : targets)
      if (t.channel->controller() == controller) return;
    Target t;
    t.channel = client.open_commands(controller);
    targets.push_back(std::move(t));
  };
  const Clock::time_point deadline = o.deadline();
  const Clock::time_point window_over = client.created() + kControllerWindow;
  int status = 0;
  try {
    for (;;) {
      // Endpoints made once their controller is known are matched sooner (measured: p50 55
      // against 90 ms) than ones made before: their announcement goes to it directly instead
      // of with the first discovery exchange. A named controller that does not announce
      // itself gets its endpoints after kControllerWindow anyway.
      for (const dds::ControllerPresence& c : client.controllers())
        if (!named || c.name == *o.controller) add(c.name);
      if (named && targets.empty() && Clock::now() >= window_over) add(*o.controller);
      bool all_answered = !targets.empty();
      for (Target& t : targets) {
        if (t.answered) continue;
        all_answered = false;
        if (t.id == 0) {
          if (!t.channel->matched()) continue;
          protocol::Command c;
          c.kind = kind;
          c.id = t.id = fresh_command_id();
          t.sent = Clock::now();
          t.channel->send(dds::to_msg(c));
        }
        if (const std::optional<jointd_msgs::CommandAck> ack = t.channel->take_ack(t.id)) {
          json::Value v = ack_json(*ack);
          if (!named) v["controller"] = t.channel->controller();
          out << json::dump(v) << '\n' << std::flush;
          t.answered = true;
          if (!ack->accepted()) status = 1;
        }
      }
      const Clock::time_point now = Clock::now();
      if (all_answered && (named || now >= window_over)) return status;
      if (now >= deadline) break;
      std::this_thread::sleep_for(std::chrono::microseconds(200));  // matching, discovery, ack
    }
  } catch (const PermissionError& e) {
    return say_not_permitted(e, name, out, err);
  }
  bool silent_one = false;
  for (const Target& t : targets) {
    if (t.answered) continue;
    silent_one = true;
    err << "jointctl " << name << ": jointd " << t.channel->controller() << " on DDS domain "
        << o.participant.domain_id << " did not answer " << protocol::to_string(kind);
    if (t.id != 0) err << " (command " << t.id << ")";
    err << " within " << o.timeout_s << " s\n";
  }
  if (!silent_one) err << "jointctl " << name << ": " << o.no_answer() << client.silence_hint() << '\n';
  return 2;
}

int simple(CommandKind kind, std::string_view name, cli::Args& args, std::ostream& out,
           std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  args.finish();
  protocol::Command c;
  c.kind = kind;
  return send_command(c, o, false, name, out, err);
}

}  // namespace

int run_enable(cli::Args& a, std::istream&, std::ostream& out, std::ostream& err) {
  return simple(CommandKind::kEnable, "enable", a, out, err);
}
int run_disable(cli::Args& a, std::istream&, std::ostream& out, std::ostream& err) {
  return simple(CommandKind::kDisable, "disable", a, out, err);
}
int run_stop(cli::Args& a, std::istream&, std::ostream& out, std::ostream& err) {
  const DdsCommandOptions o = read_dds_options(a);
  a.finish();
  return halt(CommandKind::kStop, "stop", o, out, err);
}
int run_quick_stop(cli::Args& a, std::istream&, std::ostream& out, std::ostream& err) {
  const DdsCommandOptions o = read_dds_options(a);
  a.finish();
  return halt(CommandKind::kQuickStop, "quick-stop", o, out, err);
}
int run_reset_fault(cli::Args& a, std::istream&, std::ostream& out, std::ostream& err) {
  return simple(CommandKind::kResetFault, "reset-fault", a, out, err);
}

int run_home(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  const bool wait = args.flag("--wait");
  args.finish();
  protocol::Command c;
  c.kind = CommandKind::kHome;
  return send_command(c, o, wait, "home", out, err);
}

int run_move(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  protocol::Command c;
  c.kind = CommandKind::kMoveJoints;
  // Read before finish() but complained about after it, so a typo ("--position") is reported
  // as such, with its "did you mean", rather than as a missing --positions.
  const std::optional<std::string> positions = args.option("--positions");
  if (positions) c.positions = parse_list("--positions", *positions, c.dofs);
  c.speed_scale = args.number_option("--speed-scale", 1.0);
  if (auto s = args.option("--sync")) c.synchronization = parse_sync(*s);
  const std::vector<std::string> waypoints = args.repeated_option("--waypoint");
  if (waypoints.size() > static_cast<std::size_t>(protocol::kMaxWaypoints))
    throw cli::UsageError(std::to_string(waypoints.size()) + " --waypoint: at most " +
                          std::to_string(protocol::kMaxWaypoints));
  for (const std::string& w : waypoints) {
    int n = 0;
    c.waypoints[static_cast<std::size_t>(c.waypoint_count)] = parse_list("--waypoint", w, n);
    if (n != c.dofs)
      throw cli::UsageError("--waypoint " + std::to_string(c.waypoint_count + 1) + ": " +
                       std::to_string(n) + " values, --positions has " + std::to_string(c.dofs));
    ++c.waypoint_count;
  }
  const bool wait = args.flag("--wait");
  args.finish();
  if (!positions) throw cli::UsageError("missing --positions (required)");
  return send_command(c, o, wait, "move", out, err);
}

namespace {

// "X,Y,Z" of a Cartesian option: exactly three finite numbers.
std::array<double, 3> parse_triple(std::string_view option, const std::string& text) {
  int n = 0;
  const protocol::JointArray a = parse_list(option, text, n);
  if (n != 3)
    throw cli::UsageError(std::string(option) + ": expected 3 values X,Y,Z, found " +
                     std::to_string(n) + " in '" + text + "'");
  return {a[0], a[1], a[2]};
}

// --frame base|tool (default base): the frame a Cartesian command's numbers are in.
protocol::CartesianFrame parse_frame(const std::optional<std::string>& f) {
  if (!f || *f == "base") return protocol::CartesianFrame::kBase;
  if (*f == "tool") return protocol::CartesianFrame::kTool;
  throw cli::UsageError("--frame: expected base or tool, found '" + *f + "'");
}

// The options move-linear and move-circular share: orientation, limits, speed scale.
void read_cartesian_options(cli::Args& args, protocol::Command& c) {
  protocol::CartesianTarget& t = c.cartesian;
  if (auto rpy = args.option("--rpy")) {
    t.rpy = parse_triple("--rpy", *rpy);
    t.has_rpy = true;
  }
  c.speed_scale = args.number_option("--speed-scale", 1.0);
  t.frame = parse_frame(args.option("--frame"));
  t.max_speed = args.number_option("--speed", 0.0);
  t.max_acceleration = args.number_option("--acceleration", 0.0);
  t.max_jerk = args.number_option("--jerk", 0.0);
  t.trapezoid = args.flag("--trapezoid");
  t.blend_radius = args.number_option("--blend", 0.0);
}

}  // namespace

int run_move_linear(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  protocol::Command c;
  c.kind = CommandKind::kMoveLinear;
  const std::optional<std::string> xyz = args.option("--xyz");
  if (xyz) c.cartesian.xyz = parse_triple("--xyz", *xyz);
  read_cartesian_options(args, c);
  const bool wait = args.flag("--wait");
  args.finish();
  if (!xyz) throw cli::UsageError("missing --xyz (required)");
  return send_command(c, o, wait, "move-linear", out, err);
}

int run_move_circular(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  protocol::Command c;
  c.kind = CommandKind::kMoveCircular;
  protocol::CartesianTarget& t = c.cartesian;
  const std::optional<std::string> xyz = args.option("--xyz");
  const std::optional<std::string> via = args.option("--via");
  const std::optional<std::string> centre = args.option("--centre");
  const std::optional<std::string> axis = args.option("--axis");
  const std::optional<std::string> angle = args.option("--angle");
  if (xyz) t.xyz = parse_triple("--xyz", *xyz);
  if (via) {
    t.via = parse_triple("--via", *via);
    t.has_via = true;
  }
  if (centre) {
    t.centre = parse_triple("--centre", *centre);
    t.has_centre = true;
  }
  if (axis) t.axis = parse_triple("--axis", *axis);
  if (angle) {
    int n = 0;
    t.angle = parse_list("--angle", *angle, n)[0];
    if (n != 1) throw cli::UsageError("--angle: expected one number (radians), found '" + *angle + "'");
  }
  t.orientation_follows_path = args.flag("--follow-path");
  read_cartesian_options(args, c);
  const bool wait = args.flag("--wait");
  args.finish();
  if (via.has_value() == centre.has_value())
    throw cli::UsageError("give either --via X,Y,Z with --xyz X,Y,Z, or --centre X,Y,Z with --angle A");
  if (via && !xyz) throw cli::UsageError("--via needs the arc's end point --xyz X,Y,Z");
  if (centre && !angle) throw cli::UsageError("--centre needs --angle A (radians about --axis)");
  if (centre && xyz) throw cli::UsageError("--xyz with --centre: the arc's end follows from --angle");
  if (via && (angle || axis)) throw cli::UsageError("--angle and --axis go with --centre, not --via");
  return send_command(c, o, wait, "move-circular", out, err);
}

namespace {

// jog: the jog command, renewed every renew_period until Ctrl-C (SIGINT / SIGTERM) or
// `duration` seconds, then stop. The controller ends a jog that is not renewed in time (a
// client that dies stops the arm); a jog with the same velocities while jogging is a renewal.
int jog_until_stopped(protocol::Command c, const DdsCommandOptions& o, double renew_period_s,
                      double duration_s, std::ostream& out, std::ostream& err) {
  const cli::InterruptScope interrupt;
  int connect_status = 0;
  const std::unique_ptr<DdsClient> connected = connect(o, true, "jog", out, err, connect_status);
  if (!connected) return connect_status;
  DdsClient& client = *connected;
  if (!client.wait_ready_for_commands(o.deadline())) {
    err << "jointctl jog: " << o.no_answer() << client.silence_hint() << '\n';
    return 2;
  }
  const auto seconds = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  const std::optional<jointd_msgs::CommandAck> first =
      send_and_print_ack(client, c, o, "jog", out, err);
  if (!first) return 2;
  if (!first->accepted()) return 1;

  const auto started = Clock::now();
  const auto end =
      std::isnan(duration_s) ? Clock::time_point::max() : started + seconds(duration_s);
  auto next_renewal = started + seconds(renew_period_s);
  auto last_answer = started;
  std::vector<std::uint64_t> unanswered;  // renewals sent, ack not yet seen
  int status = 0;
  while (!cli::InterruptScope::requested() && Clock::now() < end) {
    jointd_msgs::CommandAck ack;
    if (client.next_ack(ack, std::min(next_renewal, end))) {
      const auto it = std::find(unanswered.begin(), unanswered.end(), ack.id());
      if (it == unanswered.end()) continue;  // another client's
      unanswered.erase(it);
      last_answer = Clock::now();
      if (!ack.accepted()) {  // the jog is over (fault, state change, ...): say why
        out << json::dump(ack_json(ack)) << '\n' << std::flush;
        status = 1;
        break;
      }
      continue;
    }
    const auto now = Clock::now();
    if (now < next_renewal) continue;
    if (!unanswered.empty() && now - last_answer > seconds(o.timeout_s)) {
      err << "jointctl jog: jointd on DDS domain " << o.participant.domain_id
          << " answered no renewal for " << o.timeout_s << " s\n";
      status = 2;
      break;
    }
    if (unanswered.empty()) last_answer = now;  // the silence counts from the oldest renewal
    c.id = fresh_command_id();
    client.send(dds::to_msg(c));
    unanswered.push_back(c.id);
    next_renewal += seconds(renew_period_s);
    if (next_renewal < now) next_renewal = now + seconds(renew_period_s);  // late: no burst
  }

  protocol::Command stop;
  stop.kind = CommandKind::kStop;
  const std::optional<jointd_msgs::CommandAck> stopped =
      send_and_print_ack(client, stop, o, "jog", out, err);
  if (!stopped) return 2;
  if (status != 0) return status;
  return stopped->accepted() ? 0 : 1;
}

}  // namespace

int run_jog(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  protocol::Command c;
  c.kind = CommandKind::kJog;
  const std::optional<std::string> velocities = args.option("--velocities");
  const std::optional<std::string> twist = args.option("--cartesian");
  if (velocities) c.velocities = parse_list("--velocities", *velocities, c.dofs);
  c.has_velocities = true;
  if (twist) {
    // The tool's twist: vx,vy,vz (m/s) and optionally wx,wy,wz (rad/s).
    int n = 0;
    const protocol::JointArray w = parse_list("--cartesian", *twist, n);
    if (n != 3 && n != 6)
      throw cli::UsageError("--cartesian: expected vx,vy,vz (m/s) or vx,vy,vz,wx,wy,wz (m/s, rad/s), found '" +
                            *twist + "'");
    c.kind = CommandKind::kJogCartesian;
    c.has_velocities = false;
    c.dofs = 0;
    for (int k = 0; k < n; ++k) c.cartesian.twist[static_cast<std::size_t>(k)] = w[static_cast<std::size_t>(k)];
  }
  const std::optional<std::string> frame = args.option("--frame");
  c.cartesian.frame = parse_frame(frame);
  c.speed_scale = args.number_option("--speed-scale", 1.0);
  const double renew = args.number_option("--renew-period", 0.05);
  const double duration = args.number_option("--duration", NAN);  // NaN: until Ctrl-C
  args.finish();
  if (velocities.has_value() == twist.has_value())
    throw cli::UsageError("give either --velocities v1,v2,... (joints) or --cartesian vx,vy,vz[,wx,wy,wz] (the tool)");
  if (frame && !twist) throw cli::UsageError("--frame goes with --cartesian");
  if (!(renew > 0 && renew <= 1))
    throw cli::UsageError("--renew-period: expected seconds in (0, 1], found " +
                     json::describe(json::Value(renew)) +
                     " (the controller ends a jog not renewed within 0.2 s)");
  if (!std::isnan(duration) && !(duration > 0))
    throw cli::UsageError("--duration: expected seconds > 0, found " +
                     json::describe(json::Value(duration)) + " (leave it out to jog until Ctrl-C)");
  return jog_until_stopped(c, o, renew, duration, out, err);
}

}  // namespace jointd::tools
