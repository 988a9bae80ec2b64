// jointctl's side of jointd's DDS topics (docs/dds.md): one loopback-only participant (secured
// with --security) with a reader or writer on every jointd topic of one controller (its
// partition), and blocking waits with deadlines. Not thread-safe: one command uses it from one
// thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/controller_port.hpp"
#include "protocol/dds/participant.hpp"
#include "protocol/idl/jointd_msgs.h"
#include "protocol/idl/jointd_record.h"

namespace eprosima::fastdds::dds {
class DataReader;
class DataWriter;
class Publisher;
class Subscriber;
}  // namespace eprosima::fastdds::dds

namespace jointd::tools {

using Clock = std::chrono::steady_clock;

// An endpoint the permissions refuse: "not permitted to write jointd/command as CN=observer".
struct PermissionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CommandChannel;

class DdsClient {
 public:
  // The participant and every endpoint, in options.controller's partition. Throws
  // std::runtime_error (PermissionError for a refused endpoint).
  explicit DdsClient(const dds::ParticipantOptions& options);
  // The participant only: find the controllers (wait_controllers), then open() one.
  struct Deferred {};
  DdsClient(const dds::ParticipantOptions& options, Deferred);
  ~DdsClient();

  // The controllers answering (presence.hpp): waits for the first until the deadline, then
  // until `window` after this participant was created, so that every controller on the
  // domain has announced itself at least once (one announcement period).
  std::vector<dds::ControllerPresence> wait_controllers(Clock::time_point deadline,
                                                        std::chrono::milliseconds window);
  // The controllers answering so far (one per process); never waits.
  std::vector<dds::ControllerPresence> controllers() const;
  // When the participant was created (the announcement window counts from it).
  Clock::time_point created() const;
  // The endpoints in `controller`'s partition: the readers of status, events and info, and with
  // `commands` the ack reader and the command writer. Throws PermissionError when the
  // permissions of a secured participant refuse one.
  void open(const std::string& controller, bool commands);
  // Only a command writer and an ack reader in `controller`'s partition, as many as wanted (one
  // per controller: jointctl stop reaching several). Throws PermissionError as open() does.
  std::unique_ptr<CommandChannel> open_commands(const std::string& controller);

  // jointd/info (transient local): arrives once the daemon is discovered.
  std::optional<protocol::ControllerInfo> wait_info(Clock::time_point deadline);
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
  // The ack with this id (acks of other ids are skipped). It sleeps on a doorbell the ack
  // reader's listener rings, not polling the reader. Watching for the ack without sleeping was
  // slower here (bench_dds, 2 CPUs: round trip 315-436 µs against 190): the watching thread
  // holds the CPU that Fast DDS's receive threads need.
  std::optional<jointd_msgs::CommandAck> wait_ack(std::uint64_t id, Clock::time_point deadline);

  const protocol::ControllerInfo* info() const;  // once wait_info succeeded
  // Said after "no jointd answered" when an unsecured client heard a secured controller.
  std::string silence_hint() const;

  // jointd/record (the per-cycle recorder): the reader is created by the first call of either.
  // True once it has matched the daemon's writer (samples written from then on arrive).
  bool record_matched();
  bool next_record_batch(jointd_msgs::RecordBatch& out, Clock::time_point deadline);

  // jointd/params (transient local: the newest list arrives once matched). open_params() makes
  // the reader early (before a set, so the list it causes is not missed).
  void open_params();
  bool next_params(jointd_msgs::ParamList& out, Clock::time_point deadline);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};


// One controller's command writer and ack reader (DdsClient::open_commands); lives no longer
// than its DdsClient. Never waits: the caller polls.
class CommandChannel {
 public:
  ~CommandChannel();
  const std::string& controller() const { return controller_; }
  // Both endpoints matched with the controller's: a command sent now reaches it.
  bool matched() const;
  void send(const jointd_msgs::Command& command);
  // The ack with this id if it has arrived (acks of other ids are dropped).
  std::optional<jointd_msgs::CommandAck> take_ack(std::uint64_t id);

 private:
  friend class DdsClient;
  CommandChannel() = default;
  std::string controller_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataWriter* commands_ = nullptr;
  eprosima::fastdds::dds::DataReader* acks_ = nullptr;
};

// A command id no other client is likely to pick: 53 random bits (exact in JSON), never 0.
std::uint64_t fresh_command_id();

// The shared options of the DDS subcommands: --dds-domain N, --dds-profile FILE,
// --timeout S (default 3), --security DIR (or $JOINTD_SECURITY), --controller NAME.
struct DdsCommandOptions {
  dds::ParticipantOptions participant;
  double timeout_s = 3;
  std::optional<std::string> controller;  // --controller; none: the only one answering
  Clock::time_point deadline() const;
  // "no jointd on DDS domain 7 answered within 3 s"
  std::string no_answer() const;
};

// How long an unnamed command listens for the controllers on the domain before it picks the
// only one: every one announces itself once per announcement period (1 s), and a first
// answer says nothing of the others (docs/dds.md, "Named controllers"). --controller NAME does
// not wait.
inline constexpr std::chrono::milliseconds kControllerWindow = dds::kNameClaimWindow;

// jointctl's way to one controller: --controller NAME, or the only one answering. Null when
// none answers or several answer and none is named (said on err, exit_status 2), or the
// permissions refuse an endpoint (a JSON refusal on out, exit_status 1).
std::unique_ptr<DdsClient> connect(const DdsCommandOptions& o, bool commands,
                                   std::string_view command, std::ostream& out, std::ostream& err,
                                   int& exit_status);

// A refused endpoint as jointctl says it: a JSON refusal (code not_permitted) on out, the
// sentence on err. Returns the exit status (1).
int say_not_permitted(const PermissionError& e, std::string_view command, std::ostream& out,
                      std::ostream& err);

}  // namespace jointd::tools
