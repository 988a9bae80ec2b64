#include "protocol/dds/presence.hpp"

#include <unistd.h>

#include <algorithm>
#include <vector>
#include <ctime>
#include <sstream>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

namespace jointd::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// The property names: one table for both directions.
constexpr const char* kName = "jointd.controller";
constexpr const char* kRobot = "jointd.robot";
constexpr const char* kHost = "jointd.host";
constexpr const char* kPid = "jointd.pid";
constexpr const char* kSecurity = "jointd.security";
constexpr const char* kStarted = "jointd.started_ns";

std::string guid_text(const rtps::GUID_t& g) {
  std::ostringstream s;
  s << g;
  return s.str();
}

// Older first; at the same instant the smaller GUID.
bool keeps_name_over(const ControllerPresence& a, const ControllerPresence& b) {
  if (a.started_ns != b.started_ns) return a.started_ns < b.started_ns;
  return a.guid < b.guid;
}

}  // namespace

std::string ControllerPresence::describe() const {
  std::ostringstream s;
  s << name << " (robot " << robot << ", host " << host << ", pid " << pid << ", "
    << (secured ? "secured" : "unsecured") << ")";
  return s.str();
}

ControllerPresence this_process(const std::string& name, const std::string& robot, bool secured) {
  ControllerPresence p;
  p.name = name;
  p.robot = robot;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  p.pid = static_cast<long>(getpid());
  p.secured = secured;
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  p.started_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  return p;
}

std::string participant_guid(const fdds::DomainParticipant& participant) {
  return guid_text(participant.guid());
}

void announce(fdds::DomainParticipantQos& qos, const ControllerPresence& p) {
  auto& props = qos.properties().properties();
  const auto add = [&](const char* key, const std::string& value) {
    props.emplace_back(key, value, true);  // propagated: sent with the participant's discovery
  };
  add(kName, p.name);
  add(kRobot, p.robot);
  add(kHost, p.host);
  add(kPid, std::to_string(p.pid));
  add(kSecurity, p.secured ? "secured" : "unsecured");
  add(kStarted, std::to_string(p.started_ns));
}

void PresenceListener::on_participant_discovery(fdds::DomainParticipant*,
                                                rtps::ParticipantDiscoveryInfo&& info) {
  const std::string guid = guid_text(info.info.m_guid);
  std::lock_guard<std::mutex> l(mutex_);
  const auto same = [&](const ControllerPresence& c) { return c.guid == guid; };
  using Status = rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
    controllers_.erase(std::remove_if(controllers_.begin(), controllers_.end(), same),
                       controllers_.end());
    changed_.notify_all();
    return;
  }
  if (info.status == Status::DISCOVERED_PARTICIPANT) ++participants_seen_;
  ControllerPresence p;
  p.guid = guid;
  bool named = false;
  for (const auto& prop : info.info.m_properties) {
    const std::string key = prop.first();
    const std::string value = prop.second();
    if (key == kName) {
      p.name = value;
      named = true;
    } else if (key == kRobot) {
      p.robot = value;
    } else if (key == kHost) {
      p.host = value;
    } else if (key == kPid) {
      p.pid = std::atol(value.c_str());
    } else if (key == kSecurity) {
      p.secured = value == "secured";
    } else if (key == kStarted) {
      p.started_ns = std::atoll(value.c_str());
    }
  }
  // A changed announcement (a controller's re-announcement: its user data) that does not carry
  // the properties leaves what is known of the participant as it was.
  if (!named && info.status != Status::DISCOVERED_PARTICIPANT) return;
  controllers_.erase(std::remove_if(controllers_.begin(), controllers_.end(), same),
                     controllers_.end());
  if (named) controllers_.push_back(std::move(p));
  changed_.notify_all();
}

std::vector<ControllerPresence> PresenceListener::controllers() const {
  std::vector<ControllerPresence> v;
  {
    std::lock_guard<std::mutex> l(mutex_);
    v = controllers_;
  }
  std::sort(v.begin(), v.end(), [](const ControllerPresence& a, const ControllerPresence& b) {
    return a.name != b.name ? a.name < b.name : keeps_name_over(a, b);
  });
  return v;
}

std::vector<ControllerPresence> PresenceListener::wait_controllers(
    std::chrono::steady_clock::time_point deadline,
    std::chrono::steady_clock::time_point all_by) const {
  {
    std::unique_lock<std::mutex> l(mutex_);
    if (!changed_.wait_until(l, deadline, [&] { return !controllers_.empty(); }))
      return {};
  }
  std::this_thread::sleep_until(std::min(deadline, all_by));
  return controllers();
}

int PresenceListener::participants_seen() const {
  std::lock_guard<std::mutex> l(mutex_);
  return participants_seen_;
}

void Reannouncer::on_participant_discovery(fdds::DomainParticipant* self,
                                           rtps::ParticipantDiscoveryInfo&& info) {
  if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
  // Fast DDS 2.9's GUID prefix: vendor (2 bytes), host (2), process (4), participant (4).
  const auto& mine = self->guid().guidPrefix.value;
  const auto& theirs = info.info.m_guid.guidPrefix.value;
  newcomer_in_process_.store(std::equal(mine + 2, mine + 8, theirs + 2));
  newcomer_ns_.store(std::chrono::steady_clock::now().time_since_epoch().count());
}

bool Reannouncer::poll(fdds::DomainParticipant& participant, fdds::DataWriter* writer,
                       fdds::DataReader* reader, std::chrono::steady_clock::time_point now) {
  const std::int64_t newcomer = newcomer_ns_.load();
  if (newcomer == 0) return false;
  if (newcomer != schedule_from_ns_) {  // a newcomer since: its schedule from the start
    schedule_from_ns_ = newcomer;
    step_ = 0;
  }
  // A newcomer of this very process: once (see kReannounceAfterMs).
  if (step_ >= (newcomer_in_process_.load() ? std::size_t{1} : kReannounceAfterMs.size()))
    return false;
  const std::int64_t due = newcomer + std::int64_t{kReannounceAfterMs[step_]} * 1'000'000;
  if (now.time_since_epoch().count() < due) return false;
  ++step_;
  const std::string text = "jointd.announcement " + std::to_string(++announcements_);
  const std::vector<eprosima::fastrtps::rtps::octet> data(text.begin(), text.end());
  // The beacon's, padded past a send buffer's worth: the heartbeat goes with it (presence.hpp).
  std::vector<eprosima::fastrtps::rtps::octet> beacon = data;
  beacon.resize(kBeaconUserDataBytes, ' ');
  // Each a changed user data: the participant's DATA(p) first (the newcomer must know it
  // before it takes the endpoints' announcements), then the beacon's DATA(w) and DATA(r), each
  // with the heartbeat that has the newcomer ask for every endpoint announcement it missed.
  using eprosima::fastrtps::types::ReturnCode_t;
  fdds::DomainParticipantQos pq = participant.get_qos();
  pq.user_data().data_vec(data);
  bool ok = participant.set_qos(pq) == ReturnCode_t::RETCODE_OK;
  if (writer != nullptr) {
    fdds::DataWriterQos wq = writer->get_qos();
    wq.user_data().data_vec(beacon);
    ok = writer->set_qos(wq) == ReturnCode_t::RETCODE_OK && ok;
  }
  if (reader != nullptr) {
    fdds::DataReaderQos rq = reader->get_qos();
    rq.user_data().data_vec(beacon);
    ok = reader->set_qos(rq) == ReturnCode_t::RETCODE_OK && ok;
  }
  return ok;
}

std::optional<ControllerPresence> namesake(const PresenceListener& listener,
                                           const ControllerPresence& self,
                                           std::chrono::milliseconds window) {
  const auto until = std::chrono::steady_clock::now() + window;
  for (;;) {
    for (const ControllerPresence& c : listener.controllers())
      if (c.name == self.name && c.guid != self.guid && keeps_name_over(c, self)) return c;
    if (std::chrono::steady_clock::now() >= until) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace jointd::dds
