#include "protocol/dds/topics.hpp"

namespace jointd::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

template <class Qos>
void apply(Qos& q, TopicKind kind) {
  // Fast DDS would deliver a bounded type (jointd/record's batches) through shared memory
  // (data-sharing, its default AUTO) between processes of one host. Under its unit jointd has a
  // private /dev, so a reader outside cannot open the writer's segment and gets nothing; and a
  // kill -9 leaves the segment behind in /dev/shm. UDP loopback only, every topic.
  q.data_sharing().off();
  switch (kind) {
    case TopicKind::kStreaming:
      q.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
      q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      break;
    case TopicKind::kEvents:
    case TopicKind::kInfo:
    case TopicKind::kAcks:
      q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = kind == TopicKind::kEvents ? kEventHistory
                          : kind == TopicKind::kAcks ? kAckHistory
                                                     : 1;
      break;
    case TopicKind::kCommands:
      q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = kCommandHistory;
      break;
    case TopicKind::kRecord:
      q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
      q.resource_limits().max_samples = kRecordBacklog;
      q.resource_limits().max_instances = 1;
      q.resource_limits().max_samples_per_instance = kRecordBacklog;
      break;
  }
}

// Commands and acks go out the moment their endpoints match (a one-shot jointctl), when the
// other side may not have matched yet and drops the first DATA. Fast DDS repairs that only at
// its defaults' pace: the writer's heartbeat every 3 s, the reader's first ACKNACK 70 ms after
// it matched, 5 ms before answering a heartbeat or a NACK. These answer at once, send the first
// ACKNACK / heartbeat after 1 ms (not 0: Fast DDS repeats the first ACKNACK, doubling its delay,
// until the writer's heartbeat comes — from 0 that is a flood) and repeat the heartbeat every
// 10 ms — only while a sample is unacknowledged, so a few packets per command (docs/dds.md,
// "An operator's stop").
const eprosima::fastrtps::Duration_t kRepairHeartbeat(0, 10'000'000);
const eprosima::fastrtps::Duration_t kFirstRepair(0, 1'000'000);
const eprosima::fastrtps::Duration_t kAtOnce(0, 0);

bool prompt_repair(TopicKind kind) {
  return kind == TopicKind::kCommands || kind == TopicKind::kAcks;
}

}  // namespace

fdds::DataWriterQos writer_qos(TopicKind kind) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  apply(q, kind);
  if (prompt_repair(kind)) {
    auto& t = q.reliable_writer_qos().times;
    t.initialHeartbeatDelay = kFirstRepair;
    t.heartbeatPeriod = kRepairHeartbeat;
    t.nackResponseDelay = kAtOnce;
    // Not a heartbeat with every sample once the keep-last history is full (Fast DDS's
    // piggyback): each one had the reader answer at once with an ACKNACK that the other side's
    // receive thread handled before the next sample — in a command's round trip, twice. The
    // heartbeat above still follows every unacknowledged sample within 10 ms (bench_dds:
    // command -> ack 0.82-0.85x, docs/dds.md).
    q.reliable_writer_qos().disable_heartbeat_piggyback = true;
  }
  // Writers never block the bridge thread for long when a reliable reader is slow; the
  // recorder's never at all: its keep-all history fills when a recording client stops reading
  // (a suspended jointctl record), and a blocked write held the status, the acks and the
  // commands of every other client — a batch refused is counted and the client sees the gap.
  q.reliability().max_blocking_time = kind == TopicKind::kRecord
                                          ? eprosima::fastrtps::Duration_t(0, 0)
                                          : eprosima::fastrtps::Duration_t(0, 100'000'000);
  return q;
}

fdds::PublisherQos publisher_qos(const std::string& controller) {
  fdds::PublisherQos q = fdds::PUBLISHER_QOS_DEFAULT;
  if (!controller.empty()) q.partition().push_back(controller.c_str());
  return q;
}

fdds::SubscriberQos subscriber_qos(const std::string& controller) {
  fdds::SubscriberQos q = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (!controller.empty()) q.partition().push_back(controller.c_str());
  return q;
}

fdds::DataReaderQos reader_qos(TopicKind kind) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  apply(q, kind);
  if (prompt_repair(kind)) {
    auto& t = q.reliable_reader_qos().times;
    t.initialAcknackDelay = kFirstRepair;
    t.heartbeatResponseDelay = kAtOnce;
  }
  return q;
}

}  // namespace jointd::dds
