// Fast DDS participants for jointd and its clients: loopback only, no multicast, by default
// (dds-loopback.md, measured on these machines). Widening that (another interface, multicast,
// security) is a deliberate act: an XML profile file named on the command line.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "protocol/dds/presence.hpp"

namespace jointd::dds {

struct ParticipantOptions {
  int domain_id = 0;  // 0..232 (the RTPS port formula runs out above)
  std::string name = "jointd";
  // RTPS participant id (its unicast ports); -1: the first free one. Fast DDS 2.9 never reuses an
  // id within a process, so a process that creates many participants (tests) sets it.
  int participant_id = -1;
  // Optional Fast DDS XML profiles file: the participant is then created from the participant
  // profile `profile_name` in it, and nothing of the loopback configuration below applies.
  std::string profile_file;
  std::string profile_name = "jointd";
  // DDS Security (security.hpp): the identity directory; empty: unsecured.
  std::string security_dir;
  // The partition of jointd's topics: the controller's name (presence.hpp); empty: the default
  // partition. Used by the bridge and the clients for their publishers and subscribers.
  std::string controller;
  // jointd: announced with the participant's discovery (presence.hpp).
  std::optional<ControllerPresence> presence;
};

// UDPv4 only (builtin transports off: no shared memory, no default 0.0.0.0 sockets), whitelist
// 127.0.0.1, discovery by unicast to 127.0.0.1 (initial peers), empty multicast lists, 1 s
// announcements so a late joiner matches within about 0.6 s. Unicast discovery reaches the
// first kDiscoveryPeers participant ids of the domain on this host (Fast DDS's default is 4).
inline constexpr int kDiscoveryPeers = 16;
eprosima::fastdds::dds::DomainParticipantQos loopback_participant_qos(const std::string& name);

// Deletes the participant and everything it created.
struct ParticipantDeleter {
  void operator()(eprosima::fastdds::dds::DomainParticipant* p) const;
};
using ParticipantPtr =
    std::unique_ptr<eprosima::fastdds::dds::DomainParticipant, ParticipantDeleter>;

// Throws std::runtime_error saying what was wrong (bad domain id, profile file not loadable,
// unknown profile, ROS_DISCOVERY_SERVER set without a profile, Fast DDS refused); SecurityError
// (security.hpp) for a security directory or identity refused, naming the file.
ParticipantPtr create_participant(
    const ParticipantOptions& options,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

}  // namespace jointd::dds
