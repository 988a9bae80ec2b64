// What the non-real-time side (the DDS bridge, tests) can do with a running controller, without
// touching the loop's data: read the newest status snapshot, drain events and acks, submit
// commands. Every call is wait-free for the loop (triple buffer, SPSC rings underneath) and is
// made from ONE non-real-time thread (the bridge thread).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/command.hpp"
#include "protocol/event.hpp"
#include "protocol/parameters.hpp"
#include "protocol/status.hpp"

namespace jointd::protocol {

// A linear limit on several joints: min <= coefficients · q <= max (e.g. a parallelogram's angle).
struct CoupledLimitInfo {
  std::string name;
  std::vector<double> coefficients;  // one per joint
  double min = 0, max = 0;
};

// Constant facts about the controlled arm, for clients (names, limits, rates).
struct ControllerInfo {
  std::string robot;                     // the robot file's name:
  std::vector<std::string> joint_names;  // one per joint, in order
  std::vector<std::string> motor_names;  // one per motor (drive), in order
  std::vector<double> position_min, position_max, max_velocity, max_acceleration, max_jerk;
  std::vector<CoupledLimitInfo> coupled_limits;
  // Per motor, the CiA device profile of its drive (402, or 408 for a valve): what a drive's
  // device-specific EMCY code means (event.cpp). Not carried over DDS (like coupled_limits).
  std::vector<std::uint16_t> motor_profiles;
  // Per joint, the following-error limit at rest (safety min_following_error): a position
  // step's bound (daemon/command_check.hpp). Not carried over DDS.
  std::vector<double> min_following_error;
  double cycle_period_s = 0.004;
  // The live parameters' names (controller_config/param_table.hpp), by index: what an event or a
  // refusal about parameter k names.
  std::vector<std::string> param_names;
};

// coefficients · q for a joint array of the arm's size.
double coupled_value(const CoupledLimitInfo& c, const JointArray& q);

class ControllerPort {
 public:
  virtual ~ControllerPort() = default;
  virtual const ControllerInfo& info() const = 0;
  // The newest snapshot, if one was written since the last call (else false, out untouched).
  virtual bool latest_status(Status& out) = 0;
  virtual bool pop_event(Event& out) = 0;
  // Validates the command's shape against info() and queues it for the loop. Returns an ack
  // at once when the command is refused here (bad shape, outside limits, ring full); otherwise
  // nullopt, and the loop's ack arrives later through pop_ack.
  virtual std::optional<CommandAck> submit(const Command& command) = 0;
  virtual bool pop_ack(CommandAck& out) = 0;

  // Live parameters (jointctl param; daemon/params): `name := text` as command `id`. Refused at
  // once — an ack, with the whole sentence in `why` — or nullopt: the loop's ack follows
  // through pop_ack. By default a port has none.
  virtual std::optional<CommandAck> set_parameter(std::uint64_t id, std::string_view name,
                                                  std::string_view text, std::string& why);
  // The parameters and their values, when they changed since the last call (else false).
  virtual bool parameters(ParamList& /*out*/) { return false; }
};

}  // namespace jointd::protocol
