#include "tools/record_file.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "cli/args.hpp"
#include "cli/suggest.hpp"
#include "protocol/controller_state.hpp"
#include "tools/json.hpp"
#include "tools/mcap_writer.hpp"

namespace jointd::tools {

namespace {

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// The number in its shortest exact form (what json::dump writes too).
void put_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

class CsvWriter final : public RecordWriter {
 public:
  CsvWriter(const std::string& path, std::vector<Signal> signals)
      : path_(path), out_(path, std::ios::trunc), signals_(std::move(signals)) {
    if (!out_) throw std::runtime_error(path + ": cannot create the file (" + std::strerror(errno) + ")");
    out_ << "time,cycle,state,motion";
    for (const Signal& s : signals_) out_ << ',' << s.name;
    out_ << '\n';
  }
  void write(const protocol::RecordSample& s, double time_s, std::uint64_t) override {
    line_.clear();
    put_number(line_, time_s);
    line_ += ',' + std::to_string(s.cycle) + ',';
    line_ += protocol::to_string(static_cast<protocol::ControllerState>(s.state));
    line_ += ',';
    line_ += protocol::to_string(static_cast<protocol::MotionState>(s.motion));
    for (const Signal& sig : signals_) {
      line_ += ',';
      put_number(line_, signal_value(sig, s));
    }
    line_ += '\n';
    out_ << line_;
  }
  void finish() override {
    out_.close();
    if (!out_) throw std::runtime_error(path_ + ": write failed (" + std::strerror(errno) + ")");
  }

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<Signal> signals_;
  std::string line_;
};

// One JSON object per cycle: {"time", "cycle", "state", "motion", "joints": {"j1": {...}},
// "motors": {"j1": {...}}, "loop": {...}} holding the selected signals.
class McapRecordWriter final : public RecordWriter {
 public:
  McapRecordWriter(const std::string& path, const protocol::ControllerInfo& info,
                   std::vector<Signal> signals)
      : mcap_(path, ""), info_(info), signals_(std::move(signals)) {
    const std::uint16_t schema =
        mcap_.add_schema("jointd.RecordSample", "jsonschema", json::dump(schema_json()));
    channel_ = mcap_.add_channel(schema, "/jointd/record", "json");
  }
  void write(const protocol::RecordSample& s, double time_s, std::uint64_t wall_ns) override {
    json::Value m = json::Value::object();
    m["time"] = time_s;
    m["cycle"] = s.cycle;
    m["state"] = std::string(protocol::to_string(static_cast<protocol::ControllerState>(s.state)));
    m["motion"] = std::string(protocol::to_string(static_cast<protocol::MotionState>(s.motion)));
    for (const Signal& sig : signals_) group(m, sig)[std::string(sig.kind->name)] = signal_value(sig, s);
    mcap_.write(channel_, wall_ns, json::dump(m));
  }
  void finish() override { mcap_.finish(); }

 private:
  json::Value& group(json::Value& m, const Signal& sig) {
    switch (sig.kind->owner) {
      case SignalOwner::kJoint:
        return m["joints"][info_.joint_names[static_cast<std::size_t>(sig.index)]];
      case SignalOwner::kMotor:
        return m["motors"][info_.motor_names[static_cast<std::size_t>(sig.index)]];
      case SignalOwner::kLoop: break;
    }
    return m["loop"];
  }
  json::Value schema_json() {
    const auto number = [](std::string_view unit) {
      json::Value v = json::Value::object();
      v["type"] = "number";
      v["description"] = std::string(unit);
      return v;
    };
    json::Value props = json::Value::object();
    props["time"] = number("s since the recording's start (or trigger)");
    props["cycle"] = number("the loop's cycle number");
    json::Value str = json::Value::object();
    str["type"] = "string";
    props["state"] = str;
    props["motion"] = str;
    json::Value joints = json::Value::object(), motors = json::Value::object(),
                loop = json::Value::object();
    for (const Signal& sig : signals_) {
      json::Value* owner = sig.kind->owner == SignalOwner::kJoint   ? &joints
                           : sig.kind->owner == SignalOwner::kMotor ? &motors
                                                                    : &loop;
      const std::string who =
          sig.kind->owner == SignalOwner::kJoint
              ? info_.joint_names[static_cast<std::size_t>(sig.index)]
          : sig.kind->owner == SignalOwner::kMotor
              ? info_.motor_names[static_cast<std::size_t>(sig.index)]
              : std::string();
      json::Value& obj = who.empty() ? *owner : (*owner)[who];
      obj["type"] = "object";
      obj["properties"][std::string(sig.kind->name)] = number(sig.kind->unit);
    }
    const auto object_of = [](json::Value p) {
      json::Value v = json::Value::object();
      v["type"] = "object";
      v["properties"] = std::move(p);
      return v;
    };
    if (joints.is_object() && !joints.empty()) props["joints"] = object_of(joints);
    if (motors.is_object() && !motors.empty()) props["motors"] = object_of(motors);
    if (!loop.empty()) props["loop"] = loop;
    json::Value schema = json::Value::object();
    schema["type"] = "object";
    schema["properties"] = props;
    return schema;
  }

  McapWriter mcap_;
  protocol::ControllerInfo info_;
  std::vector<Signal> signals_;
  std::uint16_t channel_ = 0;
};

}  // namespace

const std::vector<SignalKind>& signal_kinds() {
  static const std::vector<SignalKind> kinds = {
      {"position", SignalOwner::kJoint, "rad (m)"},
      {"velocity", SignalOwner::kJoint, "rad/s (m/s)"},
      {"setpoint_position", SignalOwner::kJoint, "rad (m)"},
      {"setpoint_velocity", SignalOwner::kJoint, "rad/s (m/s)"},
      {"setpoint_acceleration", SignalOwner::kJoint, "rad/s^2 (m/s^2)"},
      {"following_error", SignalOwner::kJoint, "rad (m)"},
      {"effort", SignalOwner::kJoint, "N m (N)"},
      {"motor_position", SignalOwner::kMotor, "rad"},
      {"motor_position_command", SignalOwner::kMotor, "rad"},
      {"motor_torque", SignalOwner::kMotor, "N m"},
      {"motor_torque_command", SignalOwner::kMotor, "N m (valve: fraction)"},
      {"statusword", SignalOwner::kMotor, "CiA 402 0x6041"},
      {"latency", SignalOwner::kLoop, "us"},
      {"exec", SignalOwner::kLoop, "us"},
  };
  return kinds;
}

const SignalKind* find_signal_kind(std::string_view name) {
  for (const SignalKind& k : signal_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

double signal_value(const Signal& s, const protocol::RecordSample& r) {
  const auto i = static_cast<std::size_t>(s.index < 0 ? 0 : s.index);
  const protocol::RecordedJoint& j = r.joints[i];
  const protocol::RecordedMotor& m = r.motors[i];
  const std::string_view k = s.kind->name;
  if (k == "position") return j.position;
  if (k == "velocity") return j.velocity;
  if (k == "setpoint_position") return j.setpoint_position;
  if (k == "setpoint_velocity") return j.setpoint_velocity;
  if (k == "setpoint_acceleration") return j.setpoint_acceleration;
  if (k == "following_error") return j.following_error;
  if (k == "effort") return j.effort;
  if (k == "motor_position") return m.position;
  if (k == "motor_position_command") return m.position_command;
  if (k == "motor_torque") return m.torque;
  if (k == "motor_torque_command") return m.torque_command;
  if (k == "statusword") return m.statusword;
  if (k == "latency") return static_cast<double>(r.latency_ns) * 1e-3;
  return static_cast<double>(r.exec_ns) * 1e-3;  // exec
}

std::vector<Signal> signals_named(const protocol::ControllerInfo& info, std::string_view name) {
  std::vector<Signal> out;
  const std::size_t dot = name.rfind('.');
  const std::string_view kind_name = dot == std::string_view::npos ? name : name.substr(dot + 1);
  const std::string_view who = dot == std::string_view::npos ? std::string_view() : name.substr(0, dot);
  const SignalKind* kind = find_signal_kind(kind_name);
  if (kind == nullptr) {
    std::string known;
    for (const SignalKind& k : signal_kinds()) known += (known.empty() ? "" : ", ") + std::string(k.name);
    throw cli::UsageError("unknown signal '" + std::string(name) + "' (kinds: " + known +
                     "; per joint or motor as NAME.KIND, e.g. " +
                     (info.joint_names.empty() ? std::string("j1") : info.joint_names[0]) +
                     ".following_error)");
  }
  if (kind->owner == SignalOwner::kLoop) {
    if (!who.empty()) throw cli::UsageError("signal '" + std::string(name) + "': " + std::string(kind_name) + " belongs to the loop, not to " + std::string(who));
    out.push_back({kind, -1, std::string(kind->name)});
    return out;
  }
  const std::vector<std::string>& names =
      kind->owner == SignalOwner::kJoint ? info.joint_names : info.motor_names;
  for (std::size_t i = 0; i < names.size() && i < static_cast<std::size_t>(kMaxJoints); ++i) {
    if (!who.empty() && names[i] != who) continue;
    out.push_back({kind, static_cast<int>(i), names[i] + "." + std::string(kind->name)});
  }
  if (out.empty()) {
    throw cli::UsageError("signal '" + std::string(name) + "': no " +
                          (kind->owner == SignalOwner::kJoint ? "joint" : "motor") + " called '" +
                          std::string(who) + "' (" + cli::listed(names) + ")");
  }
  return out;
}

std::vector<Signal> select_signals(const protocol::ControllerInfo& info, std::string_view list) {
  std::vector<Signal> out;
  if (list.empty()) {
    for (const SignalKind& k : signal_kinds()) {
      std::vector<Signal> s = signals_named(info, k.name);
      out.insert(out.end(), s.begin(), s.end());
    }
    return out;
  }
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view item = list.substr(start, comma - start);
    if (item.empty()) throw cli::UsageError("--signals: empty entry in '" + std::string(list) + "'");
    for (Signal& s : signals_named(info, item)) {
      bool dup = false;
      for (const Signal& o : out) dup = dup || o.name == s.name;
      if (!dup) out.push_back(std::move(s));
    }
    start = comma + 1;
  }
  return out;
}

bool is_record_extension(std::string_view path) {
  return ends_with(path, ".csv") || ends_with(path, ".mcap");
}

std::unique_ptr<RecordWriter> open_record_writer(const std::string& path,
                                                 const protocol::ControllerInfo& info,
                                                 std::vector<Signal> signals) {
  if (ends_with(path, ".csv")) return std::make_unique<CsvWriter>(path, std::move(signals));
  if (ends_with(path, ".mcap"))
    return std::make_unique<McapRecordWriter>(path, info, std::move(signals));
  return nullptr;
}

}  // namespace jointd::tools
