// jointctl's side of jointd's DDS topics (docs/dds.md): one loopback-only participant with a
// reader or writer on every jointd topic, and blocking waits with deadlines. Not thread-safe:
// one command uses it from one thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "daemon/api/controller_port.hpp"
#include "daemon/dds/participant.hpp"
#include "idl/jointd_msgs.h"
#include "idl/jointd_record.h"

namespace jointd::tools {

using Clock = std::chrono::steady_clock;

class DdsClient {
 public:
  explicit DdsClient(const dds::ParticipantOptions& options);  // throws std::runtime_error
  ~DdsClient();

  // jointd/info (transient local): arrives once the daemon is discovered.
  std::optional<daemon::ControllerInfo> wait_info(Clock::time_point deadline);
  // Info, plus the command writer and the ack reader matched with the daemon's endpoints, so
  // a command sent now reaches it and its ack comes back. False at the deadline.
  bool wait_ready_for_commands(Clock::time_point deadline);
  // The next jointd/status sample.
  bool next_status(jointd_msgs::Status& out, Clock::time_point deadline);
  // The next jointd/events sample (the daemon's last 100 first, then new ones).
  bool next_event(jointd_msgs::Event& out, Clock::time_point deadline);
  // True when the events reader has matched a writer (the history then arrives promptly).
  bool events_matched() const;

  void send(const jointd_msgs::Command& command);
  // The next jointd/command_ack sample, whatever its id.
  bool next_ack(jointd_msgs::CommandAck& out, Clock::time_point deadline);
  // The ack with this id (acks of other ids are skipped).
  std::optional<jointd_msgs::CommandAck> wait_ack(std::uint64_t id, Clock::time_point deadline);

  const daemon::ControllerInfo* info() const;  // once wait_info succeeded

  // jointd/record (the per-cycle recorder): the reader is created by the first call of either.
  // True once it has matched the daemon's writer (samples written from then on arrive).
  bool record_matched();
  bool next_record_batch(jointd_msgs::RecordBatch& out, Clock::time_point deadline);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A command id no other client is likely to pick: 53 random bits (exact in JSON), never 0.
std::uint64_t fresh_command_id();

// The shared options of the DDS subcommands: --dds-domain N, --dds-profile FILE,
// --timeout S (default 3).
struct DdsCommandOptions {
  dds::ParticipantOptions participant;
  double timeout_s = 3;
  Clock::time_point deadline() const;
  // "no jointd on DDS domain 7 answered within 3 s"
  std::string no_answer() const;
};

}  // namespace jointd::tools
