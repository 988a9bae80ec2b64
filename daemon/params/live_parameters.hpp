// The non-real-time half of `jointctl param set`: a change named and written as in the robot
// file is read with the loader's own accessor, applied to a copy of the whole configuration and
// checked there as the file is (the PID's and the following error's rules, the stability of
// every loop by the book's models), so a refusal is the file's sentence. What passes is handed
// to the loop whole (Tunables) and counts once the loop's ack accepts it; one change is in
// flight at a time. Lives on the thread that calls ControllerPort (the bridge's).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "controller_config/param_table.hpp"
#include "protocol/command.hpp"
#include "protocol/parameters.hpp"

namespace jointd::daemon {

class LiveParameters {
 public:
  explicit LiveParameters(const ControllerConfig& config);

  const std::vector<ParamSpec>& table() const { return table_; }
  // The change `name := text` checked against the current set, or nullopt with the sentence in
  // `why` (unknown name, wrong type, out of range, a rule of the file, an unstable loop, one
  // change already in flight).
  std::optional<ParamChange> prepare(std::string_view name, std::string_view text,
                                     std::string& why) const;
  // The change sent to the loop as command `id`; its ack decides (on_ack).
  void begin(std::uint64_t id, const ParamChange& change);
  bool in_flight() const { return pending_id_ != 0; }
  // Every ack the loop gives passes here: the pending change's accepted ack makes it current.
  void on_ack(const protocol::CommandAck& ack);

  // The list clients see; true once after each change (and at first).
  bool take_list(protocol::ParamList& out);
  protocol::ParamList list() const;

 private:
  ControllerConfig config_;  // as jointd started, with the changes taken so far
  Tunables started_;         // the file's values at start: the limits' ceilings
  Tunables current_;
  std::vector<ParamSpec> table_;
  std::string file_;  // the robot file, absolute (ParamList::file)
  std::uint64_t version_ = 0;
  bool list_changed_ = true;
  std::uint64_t pending_id_ = 0;
  ParamChange pending_;
};

}  // namespace jointd::daemon
