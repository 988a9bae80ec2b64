#include "daemon/dds/topics.hpp"

namespace jointd::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

template <class Qos>
void apply(Qos& q, TopicKind kind) {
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

}  // namespace

fdds::DataWriterQos writer_qos(TopicKind kind) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  apply(q, kind);
  // Writers never block the bridge thread for long when a reliable reader is slow.
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 100'000'000);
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
  return q;
}

}  // namespace jointd::dds
