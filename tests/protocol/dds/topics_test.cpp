// protocol/dds/topics: the QoS both ends of every topic use (docs/dds.md's topic table), and
// that no endpoint delivers through shared memory (data-sharing).
#include <gtest/gtest.h>

#include "protocol/dds/topics.hpp"

namespace jointd::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

const TopicKind kAllKinds[] = {TopicKind::kStreaming, TopicKind::kEvents, TopicKind::kInfo,
                               TopicKind::kCommands,  TopicKind::kAcks,   TopicKind::kRecord};

// Fast DDS's default (AUTO) would use shared memory for jointd/record's bounded batches: a
// reader outside jointd's private /dev (its systemd unit) would match and get nothing.
TEST(DdsTopics, NoEndpointDeliversThroughSharedMemory) {
  for (TopicKind k : kAllKinds) {
    EXPECT_EQ(writer_qos(k).data_sharing().kind(), fdds::OFF) << static_cast<int>(k);
    EXPECT_EQ(reader_qos(k).data_sharing().kind(), fdds::OFF) << static_cast<int>(k);
  }
}

TEST(DdsTopics, BothEndsOfATopicAgreeOnReliabilityDurabilityAndHistory) {
  for (TopicKind k : kAllKinds) {
    const fdds::DataWriterQos w = writer_qos(k);
    const fdds::DataReaderQos r = reader_qos(k);
    EXPECT_EQ(w.reliability().kind, r.reliability().kind) << static_cast<int>(k);
    EXPECT_EQ(w.durability().kind, r.durability().kind) << static_cast<int>(k);
    EXPECT_EQ(w.history().kind, r.history().kind) << static_cast<int>(k);
    EXPECT_EQ(w.history().depth, r.history().depth) << static_cast<int>(k);
  }
  EXPECT_EQ(writer_qos(TopicKind::kStreaming).reliability().kind,
            fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::kCommands).reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::kCommands).durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::kAcks).durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::kAcks).history().depth, kAckHistory);
  EXPECT_EQ(writer_qos(TopicKind::kEvents).history().depth, kEventHistory);
  EXPECT_EQ(writer_qos(TopicKind::kRecord).history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::kRecord).resource_limits().max_samples, kRecordBacklog);
}

}  // namespace
}  // namespace jointd::dds
