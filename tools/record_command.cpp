// jointctl record: the daemon's per-cycle samples (jointd/record) into a CSV or MCAP file, for a
// duration, until the move finishes or a fault, or from a trigger (with what came before it).
// Every cycle is accounted for: a jump in the cycle numbers is a gap, counted and reported
// (stderr, the summary line, exit status 1) — never silent.
#include <time.h>

#include <cmath>
#include <deque>
#include <iostream>
#include <thread>

#include "cli/interrupt.hpp"
#include "protocol/dds/record_convert.hpp"
#include "tools/commands.hpp"
#include "tools/dds_json.hpp"
#include "tools/json.hpp"
#include "tools/record_file.hpp"

namespace jointd::tools {

namespace {

// --trigger 'SIGNAL>VALUE' (or <; abs(SIGNAL) compares the magnitude). A kind alone watches
// every joint's (motor's) signal of that kind.
struct Trigger {
  std::vector<Signal> signals;
  bool above = true, magnitude = false;
  double value = 0;
  bool fires(const protocol::RecordSample& s) const {
    for (const Signal& sig : signals) {
      double v = signal_value(sig, s);
      if (magnitude) v = std::fabs(v);
      if (above ? v > value : v < value) return true;
    }
    return false;
  }
};

Trigger parse_trigger(const protocol::ControllerInfo& info, const std::string& text) {
  const std::size_t op = text.find_first_of("<>");
  if (op == std::string::npos || op == 0 || op + 1 == text.size())
    throw cli::UsageError("--trigger '" + text + "': expected SIGNAL>VALUE or SIGNAL<VALUE, e.g. "
                     "'following_error>0.001' or 'abs(j2.following_error)>0.001'");
  Trigger t;
  t.above = text[op] == '>';
  std::string name = text.substr(0, op);
  if (name.size() > 5 && name.rfind("abs(", 0) == 0 && name.back() == ')') {
    t.magnitude = true;
    name = name.substr(4, name.size() - 5);
  }
  const std::string value = text.substr(op + 1);
  std::size_t used = 0;
  try {
    t.value = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !std::isfinite(t.value))
    throw cli::UsageError("--trigger '" + text + "': '" + value + "' is not a number");
  try {
    t.signals = signals_named(info, name);
  } catch (const cli::UsageError& e) {
    throw cli::UsageError("--trigger '" + text + "': " + e.what());
  }
  return t;
}

double finite_option(cli::Args& args, std::string_view name) {
  const double v = args.number_option(name, 0);
  if (!std::isfinite(v) || v < 0)
    throw cli::UsageError(std::string(name) + ": expected a number of seconds >= 0");
  return v;
}

}  // namespace

int run_record(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  const std::string output = args.required_option("--output");
  if (!is_record_extension(output))
    throw cli::UsageError("--output " + output +
                     ": the format comes from the extension, .csv or .mcap");
  const double duration = finite_option(args, "--duration");
  const std::optional<std::string> until = args.option("--until");
  if (until && *until != "finished" && *until != "fault")
    throw cli::UsageError("--until " + *until + ": expected finished or fault");
  const std::optional<std::string> trigger_text = args.option("--trigger");
  const double pre = finite_option(args, "--pre");
  if (pre > 0 && !trigger_text) throw cli::UsageError("--pre needs --trigger");
  const std::string signal_list = args.option("--signals").value_or("");
  args.finish();

  int status = 0;
  const std::unique_ptr<DdsClient> connected = connect(o, false, "record", err, err, status);
  if (!connected) return status;
  DdsClient& client = *connected;
  const std::optional<protocol::ControllerInfo> info = client.wait_info(o.deadline());
  if (!info) {
    err << "jointctl record: " << o.no_answer() << client.silence_hint() << '\n';
    return 2;
  }
  std::vector<Signal> signals = select_signals(*info, signal_list);
  std::optional<Trigger> trigger;
  if (trigger_text) trigger = parse_trigger(*info, *trigger_text);
  for (const auto deadline = o.deadline(); !client.record_matched();) {
    if (Clock::now() >= deadline) {
      err << "jointctl record: jointd on DDS domain " << o.participant.domain_id
          << " publishes no jointd/record (a jointd without the recorder?)\n";
      return 2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::unique_ptr<RecordWriter> writer;
  try {
    writer = open_record_writer(output, *info, std::move(signals));
  } catch (const std::exception& e) {
    err << "jointctl record: " << e.what() << '\n';
    return 2;
  }

  err << "jointctl record: recording jointd/record into " << output << '\n' << std::flush;
  cli::InterruptScope interrupt;
  std::int64_t wall_offset = 0;  // CLOCK_REALTIME − the stamps' clock: each batch says it
  const auto duration_ns = static_cast<std::int64_t>(std::llround(duration * 1e9));
  const auto pre_ns = static_cast<std::int64_t>(std::llround(pre * 1e9));
  std::deque<protocol::RecordSample> before;  // --pre: the samples before the trigger
  bool started = false, saw_motion = false;
  std::int64_t t0 = 0;
  std::uint64_t samples = 0, first_cycle = 0, last_cycle = 0, missing = 0, gaps = 0,
                trigger_cycle = 0;
  std::optional<std::uint64_t> dropped_first;
  std::uint64_t dropped_last = 0;
  std::string stopped_by;
  const auto put = [&](const protocol::RecordSample& s) {
    if (samples > 0 && s.cycle != last_cycle + 1) {
      ++gaps;
      missing += s.cycle > last_cycle ? s.cycle - last_cycle - 1 : 0;
    }
    if (samples == 0) first_cycle = s.cycle;
    last_cycle = s.cycle;
    ++samples;
    writer->write(s, static_cast<double>(s.stamp_ns - t0) * 1e-9,
                  static_cast<std::uint64_t>(s.stamp_ns + wall_offset));
  };
  // One sample: false once the recording is complete.
  const auto take = [&](const protocol::RecordSample& s) {
    if (!started) {
      if (trigger && !trigger->fires(s)) {
        before.push_back(s);
        while (!before.empty() && s.stamp_ns - before.front().stamp_ns > pre_ns) before.pop_front();
        return true;
      }
      started = true;
      t0 = s.stamp_ns;
      while (!before.empty() && t0 - before.front().stamp_ns > pre_ns) before.pop_front();
      trigger_cycle = s.cycle;
      for (const protocol::RecordSample& b : before) put(b);
      before.clear();
    }
    if (duration_ns > 0 && s.stamp_ns - t0 >= duration_ns) {
      stopped_by = "duration";
      return false;
    }
    put(s);
    saw_motion = saw_motion || s.motion != static_cast<std::uint8_t>(protocol::MotionState::kIdle);
    if (until == "finished" && saw_motion &&
        s.motion == static_cast<std::uint8_t>(protocol::MotionState::kIdle)) {
      stopped_by = "finished";
      return false;
    }
    if (until == "fault" &&
        s.state == static_cast<std::uint8_t>(protocol::ControllerState::kFault)) {
      stopped_by = "fault";
      return false;
    }
    return true;
  };

  jointd_msgs::RecordBatch batch;
  bool going = true;
  while (going) {
    if (interrupt.requested()) {
      stopped_by = "interrupt";
      break;
    }
    const auto deadline = std::min(o.deadline(), Clock::now() + std::chrono::milliseconds(100));
    if (!client.next_record_batch(batch, deadline)) {
      if (Clock::now() < deadline) continue;  // a slice ended (Ctrl-C is looked at)
      if (interrupt.requested()) continue;
      if (Clock::now() >= deadline && deadline == o.deadline()) {
        err << "jointctl record: no samples from jointd within " << o.timeout_s << " s\n";
        stopped_by = "timeout";
        break;
      }
      continue;
    }
    wall_offset = batch.realtime_minus_stamp_ns();
    if (!dropped_first) dropped_first = batch.dropped_in_loop();
    dropped_last = batch.dropped_in_loop();
    for (const jointd_msgs::RecordSample& m : batch.samples()) {
      if (!take(dds::from_msg(m))) {
        going = false;
        break;
      }
    }
  }
  try {
    writer->finish();
  } catch (const std::exception& e) {
    err << "jointctl record: " << e.what() << '\n';
    return 1;
  }
  json::Value summary = json::Value::object();
  summary["output"] = output;
  summary["samples"] = samples;
  summary["first_cycle"] = first_cycle;
  summary["last_cycle"] = last_cycle;
  summary["gaps"] = gaps;
  summary["missing_cycles"] = missing;
  summary["dropped_in_loop"] = dropped_first ? dropped_last - *dropped_first : 0;
  summary["stopped_by"] = stopped_by;
  if (trigger) summary["trigger_cycle"] = started ? json::Value(trigger_cycle) : json::Value();
  out << json::dump(summary) << '\n' << std::flush;
  if (missing > 0) {
    err << "jointctl record: " << missing << " cycles missing in " << gaps << " gaps (cycles "
        << first_cycle << ".." << last_cycle << ")\n";
    return 1;
  }
  if (stopped_by == "timeout") return samples == 0 ? 2 : 1;
  if (trigger && !started) {
    err << "jointctl record: the trigger never fired; nothing recorded\n";
    return 1;
  }
  return 0;
}

}  // namespace jointd::tools
