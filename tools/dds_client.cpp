#include "tools/dds_client.hpp"

#include <algorithm>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <utility>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "drivers/util/doorbell.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/dds/safe_type.hpp"
#include "protocol/dds/security.hpp"
#include "protocol/dds/topics.hpp"
#include "protocol/idl/jointd_msgsPubSubTypes.h"
#include "protocol/idl/jointd_recordPubSubTypes.h"
#include "tools/json.hpp"

namespace jointd::tools {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// The participant's topic of that name, made (and its type registered) on first use: several
// command channels share one.
fdds::Topic* make_topic(fdds::DomainParticipant& p, std::string_view name,
                        fdds::TopicDataType* type) {
  if (auto* existing = dynamic_cast<fdds::Topic*>(p.lookup_topicdescription(std::string(name)))) {
    delete type;
    return existing;
  }
  fdds::TypeSupport ts(type);
  if (ts.register_type(&p) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS: cannot register type " + ts.get_type_name());
  fdds::Topic* t = p.create_topic(std::string(name), ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("DDS: cannot create topic " + std::string(name));
  return t;
}

// Waits for a sample on `r` until the deadline, in slices (wait_for_unread_message takes a
// relative timeout).
template <class T>
bool take(fdds::DataReader* r, T& out, Clock::time_point deadline) {
  for (;;) {
    fdds::SampleInfo si;
    while (r->take_next_sample(&out, &si) == ReturnCode_t::RETCODE_OK) {
      if (si.valid_data) return true;
    }
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) return false;
    const auto slice = std::min<Clock::duration>(left, std::chrono::milliseconds(100));
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(slice).count();
    r->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1'000'000'000),
                                       static_cast<std::uint32_t>(ns % 1'000'000'000)));
  }
}

// Rung by Fast DDS's receive thread when an ack arrives: wait_ack watches this atomic, not the
// reader (a reader polled in a loop holds the lock the receive thread needs to deliver).
struct AckBell : fdds::DataReaderListener {
  util::Doorbell bell;
  void on_data_available(fdds::DataReader*) override { bell.ring(); }
};

}  // namespace

struct DdsClient::Impl {
  dds::ParticipantOptions options;
  dds::PresenceListener presence;  // outlives the participant
  AckBell ack_bell;                 // so does this
  dds::ParticipantPtr participant;
  Clock::time_point created;
  fdds::DataReader *status = nullptr, *events = nullptr, *info = nullptr, *acks = nullptr;
  fdds::DataWriter* commands = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataReader* record = nullptr;
  fdds::DataReader* params = nullptr;
  std::optional<protocol::ControllerInfo> controller;

  fdds::DataReader* record_reader() {
    if (record != nullptr) return record;
    auto* topic = make_topic(*participant, dds::kRecordTopic,
                             new dds::SafeType<jointd_msgs::RecordBatchPubSubType>());
    record = subscriber->create_datareader(topic, dds::reader_qos(dds::TopicKind::kRecord));
    if (record == nullptr) refused("read", dds::kRecordTopic);
    return record;
  }

  fdds::DataReader* params_reader() {
    if (params != nullptr) return params;
    auto* topic = make_topic(*participant, dds::kParamsTopic,
                             new dds::SafeType<jointd_msgs::ParamListPubSubType>());
    params = subscriber->create_datareader(topic, dds::reader_qos(dds::TopicKind::kInfo));
    if (params == nullptr) refused("read", dds::kParamsTopic);
    return params;
  }

  // The ack reader (ringing `bell` when given) and the command writer in the partition of
  // `sub` and `pub`.
  std::pair<fdds::DataReader*, fdds::DataWriter*> command_endpoints(fdds::Subscriber* sub,
                                                                    fdds::Publisher* pub,
                                                                    AckBell* bell) {
    auto* ack_topic = make_topic(*participant, dds::kCommandAckTopic,
                                 new dds::SafeType<jointd_msgs::CommandAckPubSubType>());
    auto* command_topic =
        make_topic(*participant, dds::kCommandTopic, new jointd_msgs::CommandPubSubType());
    // The ack reader before the command writer: the daemon then learns of it no later.
    fdds::DataReader* r =
        sub->create_datareader(ack_topic, dds::reader_qos(dds::TopicKind::kAcks), bell,
                               bell != nullptr ? fdds::StatusMask::data_available()
                                               : fdds::StatusMask::none());
    fdds::DataWriter* w =
        pub->create_datawriter(command_topic, dds::writer_qos(dds::TopicKind::kCommands));
    // Refused acks and commands: the commands are what the user is refused.
    if (!w) refused("write", dds::kCommandTopic);
    if (!r) refused("read", dds::kCommandAckTopic);
    return {r, w};
  }

  // A refused endpoint: secured, that is the permissions' doing.
  [[noreturn]] void refused(const char* verb, std::string_view topic) const {
    if (options.security_dir.empty())
      throw std::runtime_error(std::string("DDS: cannot create the ") + verb + "r of " +
                               std::string(topic));
    std::string subject = "the identity in " + options.security_dir;
    try {
      subject = dds::load_security_dir(options.security_dir).subject;
    } catch (const std::exception&) {
    }
    throw PermissionError(std::string("not permitted to ") + verb + " " + std::string(topic) +
                          " as " + subject);
  }
};

DdsClient::DdsClient(const dds::ParticipantOptions& options, Deferred)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  if (impl_->options.name == "jointd") impl_->options.name = "jointctl";
  impl_->options.presence.reset();  // clients are no controllers
  impl_->participant = dds::create_participant(impl_->options, &impl_->presence);
  impl_->created = Clock::now();
}

DdsClient::DdsClient(const dds::ParticipantOptions& options) : DdsClient(options, Deferred{}) {
  open(options.controller, true);
}

namespace {

// One per process (a starting jointd announces itself from two participants for a moment).
std::vector<dds::ControllerPresence> one_per_process(std::vector<dds::ControllerPresence> all) {
  std::vector<dds::ControllerPresence> one;
  for (const dds::ControllerPresence& c : all) {
    const bool seen = std::any_of(one.begin(), one.end(), [&](const dds::ControllerPresence& o) {
      return o.name == c.name && o.host == c.host && o.pid == c.pid;
    });
    if (!seen) one.push_back(c);
  }
  return one;
}

}  // namespace

std::vector<dds::ControllerPresence> DdsClient::wait_controllers(
    Clock::time_point deadline, std::chrono::milliseconds window) {
  return one_per_process(impl_->presence.wait_controllers(deadline, impl_->created + window));
}

std::vector<dds::ControllerPresence> DdsClient::controllers() const {
  return one_per_process(impl_->presence.controllers());
}

Clock::time_point DdsClient::created() const { return impl_->created; }

void DdsClient::open(const std::string& controller, bool commands) {
  // Secured, a refused endpoint is said once, as PermissionError, not in Fast DDS's log too.
  std::optional<dds::FastDdsErrorLog> quiet;
  if (!impl_->options.security_dir.empty()) quiet.emplace();
  fdds::DomainParticipant& p = *impl_->participant;
  auto* status_topic =
      make_topic(p, dds::kStatusTopic, new dds::SafeType<jointd_msgs::StatusPubSubType>());
  auto* events_topic =
      make_topic(p, dds::kEventsTopic, new dds::SafeType<jointd_msgs::EventPubSubType>());
  auto* info_topic =
      make_topic(p, dds::kInfoTopic, new dds::SafeType<jointd_msgs::ControllerInfoPubSubType>());
  fdds::Subscriber* sub = p.create_subscriber(dds::subscriber_qos(controller));
  fdds::Publisher* pub = p.create_publisher(dds::publisher_qos(controller));
  if (sub == nullptr || pub == nullptr) throw std::runtime_error("DDS: cannot create endpoints");
  impl_->subscriber = sub;
  if (commands) std::tie(impl_->acks, impl_->commands) = impl_->command_endpoints(sub, pub, &impl_->ack_bell);
  impl_->info = sub->create_datareader(info_topic, dds::reader_qos(dds::TopicKind::kInfo));
  if (!impl_->info) impl_->refused("read", dds::kInfoTopic);
  impl_->status = sub->create_datareader(status_topic, dds::reader_qos(dds::TopicKind::kStreaming));
  if (!impl_->status) impl_->refused("read", dds::kStatusTopic);
  impl_->events = sub->create_datareader(events_topic, dds::reader_qos(dds::TopicKind::kEvents));
  if (!impl_->events) impl_->refused("read", dds::kEventsTopic);
}

std::unique_ptr<CommandChannel> DdsClient::open_commands(const std::string& controller) {
  std::optional<dds::FastDdsErrorLog> quiet;
  if (!impl_->options.security_dir.empty()) quiet.emplace();
  std::unique_ptr<CommandChannel> c(new CommandChannel());
  c->controller_ = controller;
  c->subscriber_ = impl_->participant->create_subscriber(dds::subscriber_qos(controller));
  c->publisher_ = impl_->participant->create_publisher(dds::publisher_qos(controller));
  if (c->subscriber_ == nullptr || c->publisher_ == nullptr)
    throw std::runtime_error("DDS: cannot create endpoints");
  std::tie(c->acks_, c->commands_) = impl_->command_endpoints(c->subscriber_, c->publisher_, nullptr);
  return c;
}

CommandChannel::~CommandChannel() = default;  // the endpoints go with the participant

bool CommandChannel::matched() const {
  fdds::PublicationMatchedStatus w;
  fdds::SubscriptionMatchedStatus r;
  commands_->get_publication_matched_status(w);
  acks_->get_subscription_matched_status(r);
  return w.current_count > 0 && r.current_count > 0;
}

void CommandChannel::send(const jointd_msgs::Command& command) {
  jointd_msgs::Command copy = command;
  commands_->write(&copy);
}

std::optional<jointd_msgs::CommandAck> CommandChannel::take_ack(std::uint64_t id) {
  jointd_msgs::CommandAck a;
  fdds::SampleInfo si;
  while (acks_->take_next_sample(&a, &si) == ReturnCode_t::RETCODE_OK)
    if (si.valid_data && a.id() == id) return a;
  return std::nullopt;
}

std::string DdsClient::silence_hint() const {
  if (!impl_->options.security_dir.empty()) return "";
  for (const dds::ControllerPresence& c : impl_->presence.controllers())
    if (c.secured)
      return " (jointd " + c.name + " runs secured: it answers authenticated participants "
             "only; give --security DIR)";
  return "";
}

DdsClient::~DdsClient() {
  // Secured, tearing down logs the matches it ends ("Cannot find local reader ..."): not errors
  // of the command, kept off stderr.
  std::optional<dds::FastDdsErrorLog> quiet;
  if (!impl_->options.security_dir.empty()) quiet.emplace();
  impl_.reset();
}

std::optional<protocol::ControllerInfo> DdsClient::wait_info(Clock::time_point deadline) {
  if (impl_->controller) return impl_->controller;
  jointd_msgs::ControllerInfo m;
  if (!take(impl_->info, m, deadline)) return std::nullopt;
  impl_->controller = dds::from_msg(m);
  return impl_->controller;
}

const protocol::ControllerInfo* DdsClient::info() const {
  return impl_->controller ? &*impl_->controller : nullptr;
}

bool DdsClient::wait_ready_for_commands(Clock::time_point deadline) {
  if (!wait_info(deadline) || impl_->commands == nullptr) return false;
  for (;;) {
    fdds::PublicationMatchedStatus w;
    fdds::SubscriptionMatchedStatus r;
    impl_->commands->get_publication_matched_status(w);
    impl_->acks->get_subscription_matched_status(r);
    if (w.current_count > 0 && r.current_count > 0) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool DdsClient::next_status(jointd_msgs::Status& out, Clock::time_point deadline) {
  return take(impl_->status, out, deadline);
}

bool DdsClient::next_event(jointd_msgs::Event& out, Clock::time_point deadline) {
  return take(impl_->events, out, deadline);
}

bool DdsClient::events_matched() const {
  fdds::SubscriptionMatchedStatus r;
  impl_->events->get_subscription_matched_status(r);
  return r.current_count > 0;
}

void DdsClient::send(const jointd_msgs::Command& command) {
  jointd_msgs::Command copy = command;
  impl_->commands->write(&copy);
}

bool DdsClient::next_ack(jointd_msgs::CommandAck& out, Clock::time_point deadline) {
  return take(impl_->acks, out, deadline);
}

std::optional<jointd_msgs::CommandAck> DdsClient::wait_ack(std::uint64_t id,
                                                           Clock::time_point deadline) {
  jointd_msgs::CommandAck a;
  util::Doorbell& bell = impl_->ack_bell.bell;
  for (;;) {
    const std::uint32_t ticket = bell.ticket();  // before looking: no ack is slept through
    fdds::SampleInfo si;
    while (impl_->acks->take_next_sample(&a, &si) == ReturnCode_t::RETCODE_OK)
      if (si.valid_data && a.id() == id) return a;
    if (Clock::now() >= deadline) return std::nullopt;
    bell.wait_until(ticket, deadline);
  }
}

bool DdsClient::record_matched() {
  fdds::SubscriptionMatchedStatus r;
  impl_->record_reader()->get_subscription_matched_status(r);
  return r.current_count > 0;
}

bool DdsClient::next_params(jointd_msgs::ParamList& out, Clock::time_point deadline) {
  return take(impl_->params_reader(), out, deadline);
}

void DdsClient::open_params() { impl_->params_reader(); }

bool DdsClient::next_record_batch(jointd_msgs::RecordBatch& out, Clock::time_point deadline) {
  return take(impl_->record_reader(), out, deadline);
}

std::uint64_t fresh_command_id() {
  static std::mt19937_64 rng{std::random_device{}() ^
                             static_cast<std::uint64_t>(Clock::now().time_since_epoch().count())};
  for (;;) {
    const std::uint64_t id = rng() & ((std::uint64_t{1} << 53) - 1);
    if (id != 0) return id;
  }
}

Clock::time_point DdsCommandOptions::deadline() const {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
}

std::unique_ptr<DdsClient> connect(const DdsCommandOptions& o, bool commands,
                                   std::string_view command, std::ostream& out, std::ostream& err,
                                   int& exit_status) {
  auto client = std::make_unique<DdsClient>(o.participant, DdsClient::Deferred{});
  std::string name;
  if (o.controller) {
    name = *o.controller;
  } else {
    const std::vector<dds::ControllerPresence> found =
        client->wait_controllers(o.deadline(), kControllerWindow);
    if (found.empty()) {
      err << "jointctl " << command << ": " << o.no_answer() << '\n';
      exit_status = 2;
      return nullptr;
    }
    if (found.size() > 1) {
      err << "jointctl " << command << ": " << found.size() << " controllers answer on DDS domain "
          << o.participant.domain_id << ":";
      for (const dds::ControllerPresence& c : found) err << ' ' << c.describe() << ';';
      err << " name one with --controller NAME\n";
      exit_status = 2;
      return nullptr;
    }
    name = found.front().name;
  }
  try {
    client->open(name, commands);
  } catch (const PermissionError& e) {
    exit_status = say_not_permitted(e, command, out, err);
    return nullptr;
  }
  return client;
}

int say_not_permitted(const PermissionError& e, std::string_view command, std::ostream& out,
                      std::ostream& err) {
  json::Value v = json::Value::object();
  v["accepted"] = false;
  v["code"] = "not_permitted";
  v["reason"] = e.what();
  v["error"] = e.what();
  out << json::dump(v) << '\n' << std::flush;
  err << "jointctl " << command << ": " << e.what() << '\n';
  return 1;
}

std::string DdsCommandOptions::no_answer() const {
  std::ostringstream s;
  s << "no jointd";
  if (controller) s << " named " << *controller;
  s << " on DDS domain " << participant.domain_id << " answered within " << timeout_s << " s";
  return s.str();
}

}  // namespace jointd::tools
