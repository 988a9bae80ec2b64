// protocol/dds/participant: the loopback-only configuration, checked in the QoS and in what a
// participant actually announces to its peers (its locators, learnt through discovery).
#include "protocol/dds/participant.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "tests/daemon/dds/fake_port.hpp"

namespace jointd::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

bool is_loopback_unicast(const rtps::Locator_t& l) {
  return l.kind == LOCATOR_KIND_UDPv4 && !rtps::IPLocator::isMulticast(l) &&
         rtps::IPLocator::toIPv4string(l).starts_with("127.");
}

TEST(DdsParticipant, LoopbackQosHasNoMulticastAndOnlyLoopbackAddresses) {
  const fdds::DomainParticipantQos q = loopback_participant_qos("t");
  EXPECT_FALSE(q.transport().use_builtin_transports);
  ASSERT_EQ(q.transport().user_transports.size(), 1u);
  auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      q.transport().user_transports[0]);
  ASSERT_NE(udp, nullptr) << "the only transport is UDPv4 (no shared memory, no TCP)";
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
  const auto& b = q.wire_protocol().builtin;
  EXPECT_TRUE(b.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(q.wire_protocol().default_multicast_locator_list.empty());
  for (const auto* list : {&b.metatrafficUnicastLocatorList, &b.initialPeersList,
                           &q.wire_protocol().default_unicast_locator_list}) {
    ASSERT_FALSE(list->empty());
    for (const rtps::Locator_t& l : *list) EXPECT_TRUE(is_loopback_unicast(l)) << l;
  }
  EXPECT_EQ(b.discovery_config.leaseDuration_announcementperiod.seconds, 1);
}

// Records the locators every discovered participant announces.
struct Recorder : fdds::DomainParticipantListener {
  std::mutex m;
  std::condition_variable cv;
  std::vector<rtps::Locator_t> unicast, multicast;
  std::vector<std::string> names;
  void on_participant_discovery(fdds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    std::lock_guard<std::mutex> l(m);
    names.push_back(info.info.m_participantName.to_string());
    for (const auto* r : {&info.info.metatraffic_locators, &info.info.default_locators}) {
      unicast.insert(unicast.end(), r->unicast.begin(), r->unicast.end());
      multicast.insert(multicast.end(), r->multicast.begin(), r->multicast.end());
    }
    cv.notify_all();
  }
  bool wait_for(const std::string& name) {
    std::unique_lock<std::mutex> l(m);
    return cv.wait_for(l, std::chrono::seconds(5),
                       [&] { return std::find(names.begin(), names.end(), name) != names.end(); });
  }
};

void expect_announces_loopback_only(const ParticipantOptions& announcer) {
  Recorder rec;
  ParticipantOptions o;
  o.domain_id = announcer.domain_id;
  o.name = "observer";
  o.participant_id = 0;
  ParticipantPtr observer = create_participant(o, &rec);
  ParticipantPtr p = create_participant(announcer);
  const std::string name = p->get_qos().name().to_string();
  ASSERT_TRUE(rec.wait_for(name)) << "the observer never discovered " << name;
  std::lock_guard<std::mutex> l(rec.m);
  EXPECT_TRUE(rec.multicast.empty())
      << rec.multicast.size() << " multicast locators, first " << rec.multicast.front();
  ASSERT_FALSE(rec.unicast.empty());
  for (const rtps::Locator_t& loc : rec.unicast) EXPECT_TRUE(is_loopback_unicast(loc)) << loc;
}

// A controller's re-announced beacon must be more than a send buffer's worth, or Fast DDS sends
// it without the heartbeat that has a newcomer ask for the endpoints it missed (presence.hpp);
// the shipped XML twin says the same.
void expect_beacon_sized_buffers(const fdds::DomainParticipantQos& q, const char* what) {
  ASSERT_EQ(q.transport().user_transports.size(), 1u) << what;
  auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      q.transport().user_transports[0]);
  ASSERT_NE(udp, nullptr) << what;
  EXPECT_EQ(udp->sendBufferSize, kSendBufferBytes) << what;
  EXPECT_EQ(udp->maxMessageSize, kSendBufferBytes) << what;
  EXPECT_EQ(udp->maxInitialPeersRange, static_cast<std::uint32_t>(kDiscoveryPeers)) << what;
}

TEST(DdsParticipant, TheBeaconIsMoreThanASendBufferInTheQosAndTheShippedProfile) {
  static_assert(kBeaconUserDataBytes > kSendBufferBytes);
  static_assert(kBeaconUserDataBytes + 4096 < 65535);  // one announcement, below 64 KiB
  expect_beacon_sized_buffers(loopback_participant_qos("t"), "built-in");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(JOINTD_SOURCE_DIR "/protocol/dds/profiles/loopback.xml"),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  fdds::DomainParticipantQos xml;
  ASSERT_EQ(factory->get_participant_qos_from_profile("jointd", xml),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  expect_beacon_sized_buffers(xml, "loopback.xml");
}

TEST(DdsParticipant, AnnouncesOnlyLoopbackUnicastLocators) {
  ParticipantOptions o;
  o.domain_id = test::unique_domain();
  o.name = "announcer";
  o.participant_id = 1;
  expect_announces_loopback_only(o);
}

TEST(DdsParticipant, ShippedLoopbackProfileIsUsedAndStaysOnLoopback) {
  ParticipantOptions o;
  o.domain_id = test::unique_domain();
  o.profile_file = JOINTD_SOURCE_DIR "/protocol/dds/profiles/loopback.xml";
  {
    ParticipantPtr p = create_participant(o);
    EXPECT_EQ(p->get_qos().name().to_string(), "jointd_profile") << "profile not applied";
  }
  expect_announces_loopback_only(o);
}

TEST(DdsParticipant, BadProfileFileOrNameIsAClearError) {
  ParticipantOptions o;
  o.domain_id = test::unique_domain();
  o.profile_file = "/nonexistent/jointd.xml";
  try {
    create_participant(o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/jointd.xml"), std::string::npos) << e.what();
  }
  o.profile_file = JOINTD_SOURCE_DIR "/protocol/dds/profiles/loopback.xml";
  o.profile_name = "nosuch";
  try {
    create_participant(o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no usable participant profile 'nosuch'"),
              std::string::npos)
        << e.what();
  }
  o = ParticipantOptions{};
  o.domain_id = 233;
  EXPECT_THROW(create_participant(o), std::runtime_error);
}

TEST(DdsParticipant, RefusesRosDiscoveryServerWithoutAProfile) {
  ASSERT_EQ(setenv("ROS_DISCOVERY_SERVER", "127.0.0.1:11811", 1), 0);
  ParticipantOptions o;
  o.domain_id = test::unique_domain();
  try {
    create_participant(o);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ROS_DISCOVERY_SERVER"), std::string::npos);
  }
  unsetenv("ROS_DISCOVERY_SERVER");
}

}  // namespace
}  // namespace jointd::dds
