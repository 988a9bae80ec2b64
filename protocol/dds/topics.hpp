// The topics jointd serves and the QoS both ends use (docs/dds.md). One place, so the bridge and
// its clients cannot drift apart.
#pragma once

#include <string>
#include <string_view>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

namespace jointd::dds {

inline constexpr std::string_view kJointStatesTopic = "rt/joint_states";  // ROS 2 /joint_states
inline constexpr std::string_view kStatusTopic = "jointd/status";
inline constexpr std::string_view kEventsTopic = "jointd/events";
inline constexpr std::string_view kInfoTopic = "jointd/info";
inline constexpr std::string_view kCommandTopic = "jointd/command";
inline constexpr std::string_view kCommandAckTopic = "jointd/command_ack";
inline constexpr std::string_view kRecordTopic = "jointd/record";  // the per-cycle recorder
inline constexpr std::string_view kParamsTopic = "jointd/params";  // the live parameters (kInfo)
// A writer and a reader of jointd's that nobody else matches (no samples): their changed QoS is
// what re-sends the controller's endpoint announcements to a newcomer (presence.hpp,
// Reannouncer) without touching the endpoints clients are matched with.
inline constexpr std::string_view kBeaconTopic = "jointd/beacon";

inline constexpr int kEventHistory = 100;   // jointd/events: a late joiner gets the last 100
inline constexpr int kCommandHistory = 10;  // jointd/command
inline constexpr int kAckHistory = 32;      // jointd/command_ack

enum class TopicKind {
  kStreaming,  // best effort, volatile, keep last 1 (status, joint states)
  kEvents,     // reliable, transient local, keep last kEventHistory
  kInfo,       // reliable, transient local, keep last 1
  kCommands,   // reliable, volatile, keep last kCommandHistory (a restarted daemon must
               // never see an old command)
  kAcks,       // reliable, transient local, keep last kAckHistory: an ack written before the
               // daemon had matched the client's reader still reaches it (clients filter by id)
  kRecord,     // reliable, volatile, keep all (bounded by kRecordBacklog batches): every cycle's
               // sample reaches a recording client; a batch that cannot be queued is counted
};

inline constexpr int kRecordBacklog = 256;  // jointd/record batches queued per writer / reader

eprosima::fastdds::dds::DataWriterQos writer_qos(TopicKind kind);
// Every jointd/* topic of a controller is in the partition of its name (docs/dds.md, "Named
// controllers"), so two controllers on one domain never see each other's commands and a client
// that names one hears only it; "" is the default partition. rt/joint_states stays in the
// default partition, where a plain ROS 2 reader looks.
eprosima::fastdds::dds::PublisherQos publisher_qos(const std::string& controller);
eprosima::fastdds::dds::SubscriberQos subscriber_qos(const std::string& controller);
eprosima::fastdds::dds::DataReaderQos reader_qos(TopicKind kind);

}  // namespace jointd::dds
