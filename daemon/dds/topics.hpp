// The topics jointd serves and the QoS both ends use (docs/dds.md). One place, so the bridge and
// its clients cannot drift apart.
#pragma once

#include <string_view>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace jointd::dds {

inline constexpr std::string_view kJointStatesTopic = "rt/joint_states";  // ROS 2 /joint_states
inline constexpr std::string_view kStatusTopic = "jointd/status";
inline constexpr std::string_view kEventsTopic = "jointd/events";
inline constexpr std::string_view kInfoTopic = "jointd/info";
inline constexpr std::string_view kCommandTopic = "jointd/command";
inline constexpr std::string_view kCommandAckTopic = "jointd/command_ack";
inline constexpr std::string_view kRecordTopic = "jointd/record";  // the per-cycle recorder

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
eprosima::fastdds::dds::DataReaderQos reader_qos(TopicKind kind);

}  // namespace jointd::dds
