#include "protocol/dds/participant.hpp"

#include <cstdlib>
#include <optional>
#include <stdexcept>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "protocol/dds/security.hpp"

namespace jointd::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

fdds::DomainParticipantQos loopback_participant_qos(const std::string& name) {
  // Start from the built-in defaults, not the factory's (an XML file named by
  // FASTRTPS_DEFAULT_PROFILES_FILE could have changed those).
  fdds::DomainParticipantQos q;
  q.name(name);

  auto& tr = q.transport();
  tr.use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  udp->maxInitialPeersRange = kDiscoveryPeers;  // the daemon, a few jointctl, ROS 2 nodes
  udp->sendBufferSize = kSendBufferBytes;  // the beacon's heartbeat (presence.hpp)
  udp->maxMessageSize = kSendBufferBytes;
  tr.user_transports.clear();
  tr.user_transports.push_back(udp);

  rtps::Locator_t lo;
  rtps::IPLocator::setIPv4(lo, 127, 0, 0, 1);  // port 0: the well-known ports of the domain
  auto& wire = q.wire_protocol();
  auto& b = wire.builtin;
  // Unicast set and multicast empty: Fast DDS then neither joins nor sends to 239.255.0.1.
  b.metatrafficUnicastLocatorList.clear();
  b.metatrafficUnicastLocatorList.push_back(lo);
  b.metatrafficMulticastLocatorList.clear();
  b.initialPeersList.clear();
  b.initialPeersList.push_back(lo);  // participant ids 0..3 of the domain on this host
  wire.default_unicast_locator_list.clear();
  wire.default_unicast_locator_list.push_back(lo);
  wire.default_multicast_locator_list.clear();
  b.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
  return q;
}

void ParticipantDeleter::operator()(fdds::DomainParticipant* p) const {
  if (p == nullptr) return;
  p->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
}

ParticipantPtr create_participant(const ParticipantOptions& o,
                                  fdds::DomainParticipantListener* listener) {
  if (o.domain_id < 0 || o.domain_id > 232)
    throw std::runtime_error("DDS domain id " + std::to_string(o.domain_id) + " outside 0..232");
  // The files first: a refusal names the file, before Fast DDS is asked anything.
  std::optional<SecurityFiles> security;
  if (!o.security_dir.empty()) security = load_security_dir(o.security_dir);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos q;
  if (!o.profile_file.empty()) {
    if (factory->load_XML_profiles_file(o.profile_file) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("DDS profile file " + o.profile_file +
                               ": cannot be read or is not a Fast DDS XML profiles file");
    if (factory->get_participant_qos_from_profile(o.profile_name, q) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("DDS profile file " + o.profile_file +
                               ": no usable participant profile '" + o.profile_name + "'");
  } else {
    // Fast DDS turns a simple-discovery participant into a discovery-server client when this is
    // set, sending to whatever address it names: not loopback-only any more.
    if (const char* s = std::getenv("ROS_DISCOVERY_SERVER"); s != nullptr && *s != '\0')
      throw std::runtime_error(
          std::string("ROS_DISCOVERY_SERVER is set (") + s +
          "): unset it, or name an XML profile file to use a discovery server deliberately");
    q = loopback_participant_qos(o.name);
    q.wire_protocol().participant_id = o.participant_id;
  }
  if (o.presence) announce(q, *o.presence);
  if (security) apply_security(q, *security);
  // Fast DDS says why it refuses a secured participant only in its log.
  std::optional<FastDdsErrorLog> log;
  if (security) log.emplace();
  // Everything but data_on_readers: a participant listener with it would be called in place
  // of every reader's own on_data_available (the bridge's command listener then never ran).
  fdds::StatusMask mask = fdds::StatusMask::all();
  mask >> fdds::StatusMask::data_on_readers();
  fdds::DomainParticipant* p = factory->create_participant(o.domain_id, q, listener, mask);
  if (p == nullptr) {
    if (security) throw SecurityError(describe_refusal(*security, log->lines()));
    if (!o.profile_file.empty())
      throw std::runtime_error("DDS profile file " + o.profile_file + ": participant profile '" +
                               o.profile_name + "' refused by Fast DDS");
    throw std::runtime_error("Fast DDS could not create a participant on domain " +
                             std::to_string(o.domain_id));
  }
  return ParticipantPtr(p);
}

}  // namespace jointd::dds
