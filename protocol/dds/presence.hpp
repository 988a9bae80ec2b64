// Which controllers are on the domain (docs/dds.md, "Named controllers"). Every jointd announces
// its name, host, pid, robot and security mode as properties of its participant (sent with
// discovery); a PresenceListener records those of the participants it discovers. jointd refuses
// a name another jointd already has; jointctl picks the controller it talks to from them.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace eprosima::fastdds::dds {
class DataReader;
class DataWriter;
}  // namespace eprosima::fastdds::dds

namespace jointd::dds {

struct ControllerPresence {
  std::string name;   // the controller's name: its topics' partition
  std::string robot;  // the robot file's name
  std::string host;
  long pid = 0;
  bool secured = false;
  std::int64_t started_ns = 0;  // CLOCK_REALTIME at start: the older of two namesakes keeps it
  std::string guid;             // the participant's, as Fast DDS prints it

  // "puma560 (robot puma560, host rig1, pid 4242, secured)"
  std::string describe() const;
};

// This process as a controller called `name`: host name, pid, now.
ControllerPresence this_process(const std::string& name, const std::string& robot, bool secured);

// The participant's GUID as ControllerPresence::guid holds it.
std::string participant_guid(const eprosima::fastdds::dds::DomainParticipant& participant);

// Puts the presence into the participant's QoS as propagated properties (jointd.*).
void announce(eprosima::fastdds::dds::DomainParticipantQos& qos, const ControllerPresence& p);

// Records the controllers among the participants discovered (those with a jointd.controller
// property); forgets those that leave. Safe to read from any thread.
class PresenceListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

  // The controllers discovered so far, by name (ties: by start).
  std::vector<ControllerPresence> controllers() const;
  // Waits until at least one controller is known or the deadline passes; then, if one is,
  // until `all_by` (not past the deadline), so that the others are known too.
  std::vector<ControllerPresence> wait_controllers(
      std::chrono::steady_clock::time_point deadline,
      std::chrono::steady_clock::time_point all_by) const;
  // Participants discovered at all (controllers or not).
  int participants_seen() const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<ControllerPresence> controllers_;
  int participants_seen_ = 0;
};

// Fast DDS 2.9 starts a new participant's reception only after its first announcement has gone
// out (RTPSParticipantImpl::enable: the builtin protocols, then "start reception"), so when a
// controller answers that announcement at once (≈ 0.3 ms here) the newcomer sometimes drops the
// answer and hears of the controller only at its next periodic announcement, up to 1 s later:
// jointctl's bimodal 0.07 s / 0.7-0.95 s (docs/dds.md, "An operator's stop"). A Reannouncer,
// the listener of a controller's participant, notes each new participant; poll() — from a
// thread of the owner's, often — then announces the participant again kReannounceAfterMs later
// (its user data changed: one DATA(p) to every peer), when the newcomer listens, and the given
// writer and reader too (the beacon, kBeaconTopic): the newcomer also dropped the first
// heartbeats of the endpoint discovery, and without a heartbeat it asks for the controller's
// endpoints only when its first ACKNACK is due, 70 ms after it learned of the controller (the
// built-in readers' fixed initialAcknackDelay), or at the next periodic heartbeat, 1 s later.
// Fast DDS 2.9 piggybacks a heartbeat on a built-in writer's data only when its history is full
// or a send buffer's worth of bytes has gone since its last one, so the beacon's re-announced
// DATA(w) and DATA(r) carry kBeaconUserDataBytes of user data, more than the send buffer
// (kSendBufferBytes): each then goes with the heartbeat (docs/dds.md, "An operator's stop").
class Reannouncer : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  // Announces `participant` again if one is due by `now`. True if it did.
  bool poll(eprosima::fastdds::dds::DomainParticipant& participant,
            eprosima::fastdds::dds::DataWriter* writer, eprosima::fastdds::dds::DataReader* reader,
            std::chrono::steady_clock::time_point now);
  std::uint64_t announcements() const { return announcements_.load(); }

 private:
  std::atomic<std::int64_t> newcomer_ns_{0};  // the last newcomer's discovery (steady_clock)
  std::atomic<bool> newcomer_in_process_{false};  // and whether it is of this process
  std::atomic<std::uint64_t> announcements_{0};
  std::int64_t schedule_from_ns_ = 0;  // poll()'s thread: the newcomer being served
  std::size_t step_ = 0;               // and how many of its announcements went out
};
// After a newcomer: three packets to each peer every 10-25 ms over its first 100 ms (its
// reception and endpoint discovery start 5-50 ms after its first announcement, the later under
// load), then twice more (bench_stop: the 1 s mode gone, p99 1044 -> 123-141 ms). A newcomer of
// this same process (tests: a bridge and its clients in one process) gets the first only: with
// the whole schedule, in-process clients discovering the controller meanwhile were left
// unmatched (Fast DDS 2.9's intraprocess path; test_dds_bridge / test_dds_commands under ctest
// -j2: 3 of 17 failed). Changing the command reader's and ack writer's QoS instead of the
// beacon's did that to clients of other processes too.
inline constexpr std::array<int, 9> kReannounceAfterMs{5, 15, 30, 45, 60, 80, 100, 150, 250};

// The send buffer of every participant's UDP transport, and its largest message (Fast DDS refuses
// a send buffer below the largest message; larger samples go in fragments): one padded beacon
// announcement is then more than a buffer's worth.
inline constexpr std::uint32_t kSendBufferBytes = 40000;
// The beacon's user data in a re-announcement: past a send buffer's worth by 8 000 bytes, and
// the announcement well below 64 KiB (an announcement of ≈ 66 000 bytes was never sent, silently:
// bench_stop's slow mode came back). Two such announcements per step, nine steps per newcomer:
// ≈ 0.9 MB to each peer over loopback.
inline constexpr std::size_t kBeaconUserDataBytes = 48000;

// How long jointd listens for a namesake before it takes its name: one participant announcement
// period (1 s, participant.cpp) and a margin, so an existing jointd has announced itself at least
// once even if our first announcements crossed its own. It usually answers within milliseconds.
inline constexpr std::chrono::milliseconds kNameClaimWindow{1200};

// The other controller with our name that keeps it (it started first, or at the same instant
// with the smaller GUID), if one answers within `window`; nullopt: the name is ours.
std::optional<ControllerPresence> namesake(const PresenceListener& listener,
                                           const ControllerPresence& self,
                                           std::chrono::milliseconds window);

}  // namespace jointd::dds
