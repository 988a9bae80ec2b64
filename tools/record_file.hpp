// What `jointctl record` keeps of the recorder's samples (protocol/record_sample.hpp) and the files
// it writes: CSV (one row per cycle, one column per signal) and MCAP (one JSON message per cycle on
// /jointd/record, with a JSON schema). Signals are named per joint / motor: "j2.following_error",
// "j2.motor_torque_command"; the kinds are the table below.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/controller_port.hpp"
#include "protocol/record_sample.hpp"

namespace jointd::tools {

enum class SignalOwner { kJoint, kMotor, kLoop };

struct SignalKind {
  std::string_view name;  // "following_error"
  SignalOwner owner;
  std::string_view unit;  // "rad" (m for a prismatic joint), "N·m", "us", ...
};

// Every kind, in the order files list them.
const std::vector<SignalKind>& signal_kinds();
const SignalKind* find_signal_kind(std::string_view name);

// One column: a kind, and the joint / motor it belongs to (−1 for loop signals).
struct Signal {
  const SignalKind* kind = nullptr;
  int index = -1;
  std::string name;  // "j2.following_error", "latency"
};

// The value of one signal in a sample.
double signal_value(const Signal& s, const protocol::RecordSample& sample);

// `list`: comma-separated kinds ("position,setpoint_position") or full names
// ("j2.following_error"); empty: every signal. Throws cli::UsageError naming a wrong entry.
std::vector<Signal> select_signals(const protocol::ControllerInfo& info, std::string_view list);
// One signal by its name or kind; a kind alone means every joint's (or motor's).
std::vector<Signal> signals_named(const protocol::ControllerInfo& info, std::string_view name);

class RecordWriter {
 public:
  virtual ~RecordWriter() = default;
  // time_s: the row's time axis (0 at the start or trigger); wall_ns: for MCAP's log time.
  virtual void write(const protocol::RecordSample& s, double time_s, std::uint64_t wall_ns) = 0;
  virtual void finish() = 0;  // throws std::runtime_error on a write error
};

// By the file's extension (.csv or .mcap; nullopt otherwise). Throws std::runtime_error when the
// file cannot be created.
std::unique_ptr<RecordWriter> open_record_writer(const std::string& path,
                                                 const protocol::ControllerInfo& info,
                                                 std::vector<Signal> signals);
bool is_record_extension(std::string_view path);

}  // namespace jointd::tools
