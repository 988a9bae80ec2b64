#include "daemon/dds/bridge.hpp"

#include <sys/prctl.h>

#include <algorithm>
#include <ctime>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "daemon/command_check.hpp"
#include "daemon/dds/command_decode.hpp"
#include "drivers/util/clock.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/dds/record_convert.hpp"
#include "protocol/dds/safe_type.hpp"
#include "protocol/dds/security.hpp"
#include "protocol/dds/topics.hpp"
#include "protocol/idl/jointd_msgsPubSubTypes.h"
#include "protocol/idl/jointd_recordPubSubTypes.h"
#include "protocol/idl/ros2_joint_statePubSubTypes.h"

namespace jointd::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr std::int32_t kCommandBacklog = 256;  // commands received, not yet taken
// With the loop's doorbell the bridge needs no timer; it still looks this often, so a loop that
// stopped ringing (shut down) cannot leave a command's ack or the last events unpublished.
constexpr std::chrono::milliseconds kIdleLook{100};

fdds::Topic* make_topic(fdds::DomainParticipant& p, std::string_view name,
                        fdds::TopicDataType* type) {
  fdds::TypeSupport ts(type);
  if (ts.register_type(&p) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS: cannot register type " + ts.get_type_name());
  fdds::Topic* t = p.create_topic(std::string(name), ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("DDS: cannot create topic " + std::string(name));
  return t;
}

}  // namespace

struct DdsBridge::Impl : fdds::DataReaderListener {
  protocol::ControllerPort& port;
  BridgeOptions options;
  Reannouncer reannouncer;  // the participant's listener: outlives it
  ParticipantPtr participant;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataWriter* beacon_writer = nullptr;  // kBeaconTopic: may be null, as the reader
  fdds::DataReader* beacon_reader = nullptr;
  fdds::DataWriter *joint_states = nullptr, *status = nullptr, *events = nullptr, *info = nullptr,
                   *acks = nullptr, *record = nullptr, *params = nullptr;
  fdds::DataReader* commands = nullptr;

  std::thread thread;
  util::Doorbell own_bell;  // when the loop gives none: rung by the listener and stop() only
  util::Doorbell& bell;
  std::atomic<bool> stopping{false};
  // Held for a turn (every port call and everything below): by the bridge thread or by the
  // command listener, never both. True between start() and stop(): the listener may take turns.
  std::mutex turn_mutex;
  std::atomic<bool> listener_turns{false};

  // Turn data (under turn_mutex).
  // CLOCK_REALTIME − the loop's clock, now (ROS 2 stamps, record batches).
  std::int64_t realtime_minus_loop_clock_ns() const {
    return util::realtime_minus_monotonic_ns() + options.monotonic_minus_loop_clock_ns;
  }
  protocol::Status snapshot;
  bool snapshot_pending = false;
  std::chrono::steady_clock::time_point next_status_due{};
  std::uint8_t last_state = 0;
  jointd_msgs::Status status_msg;
  sensor_msgs::msg::dds_::JointState_ joint_state_msg;
  jointd_msgs::RecordBatch record_batch;
  jointd_msgs::Command command_msg;
  std::chrono::steady_clock::time_point record_flush_due{};  // of the batch being filled
  std::uint64_t record_batches = 0;

  mutable std::mutex counters_mutex;
  BridgeCounters counters;

  Impl(protocol::ControllerPort& p, BridgeOptions o)
      : port(p), options(std::move(o)), bell(options.wake ? *options.wake : own_bell) {
    // Every bridge is a controller clients can find (presence.hpp); jointd names its own.
    if (!options.participant.presence)
      options.participant.presence = this_process(options.participant.controller, port.info().robot,
                                                  !options.participant.security_dir.empty());
    participant = create_participant(options.participant, &reannouncer);
    fdds::DomainParticipant& dp = *participant;
    auto* joint_states_topic =
        make_topic(dp, kJointStatesTopic, new sensor_msgs::msg::dds_::JointState_PubSubType());
    auto* status_topic = make_topic(dp, kStatusTopic, new jointd_msgs::StatusPubSubType());
    auto* events_topic = make_topic(dp, kEventsTopic, new jointd_msgs::EventPubSubType());
    auto* info_topic = make_topic(dp, kInfoTopic, new jointd_msgs::ControllerInfoPubSubType());
    auto* command_topic =
        make_topic(dp, kCommandTopic, new SafeType<jointd_msgs::CommandPubSubType>());
    auto* ack_topic = make_topic(dp, kCommandAckTopic, new jointd_msgs::CommandAckPubSubType());
    auto* params_topic = make_topic(dp, kParamsTopic, new jointd_msgs::ParamListPubSubType());
    auto* record_topic = options.recorder != nullptr
                             ? make_topic(dp, kRecordTopic, new jointd_msgs::RecordBatchPubSubType())
                             : nullptr;

    // jointd's topics in the partition of the controller's name; rt/joint_states in the default
    // one, for ROS 2 (topics.hpp).
    publisher = dp.create_publisher(publisher_qos(options.participant.controller));
    subscriber = dp.create_subscriber(subscriber_qos(options.participant.controller));
    fdds::Publisher* ros_publisher = dp.create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (publisher == nullptr || subscriber == nullptr || ros_publisher == nullptr)
      throw std::runtime_error("DDS: cannot create publisher / subscriber");
    const auto writer = [&](fdds::Topic* t, TopicKind k, fdds::Publisher* pub) {
      fdds::DataWriter* w = pub->create_datawriter(t, writer_qos(k));
      if (w == nullptr) refused("write", t->get_name());
      return w;
    };
    if (options.publish_joint_states)
      joint_states = writer(joint_states_topic, TopicKind::kStreaming, ros_publisher);
    status = writer(status_topic, TopicKind::kStreaming, publisher);
    events = writer(events_topic, TopicKind::kEvents, publisher);
    info = writer(info_topic, TopicKind::kInfo, publisher);
    params = writer(params_topic, TopicKind::kInfo, publisher);
    acks = writer(ack_topic, TopicKind::kAcks, publisher);
    if (record_topic != nullptr) record = writer(record_topic, TopicKind::kRecord, publisher);
    // The topic's keep-last history would let a burst from several clients overwrite commands
    // before this thread took them — lost without an ack or a journal line. Keep all (bounded):
    // what does not fit stays unacknowledged, and reliability sends it again.
    fdds::DataReaderQos command_qos = reader_qos(TopicKind::kCommands);
    command_qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    command_qos.resource_limits().max_samples = kCommandBacklog;
    command_qos.resource_limits().max_instances = 1;
    command_qos.resource_limits().max_samples_per_instance = kCommandBacklog;
    commands = subscriber->create_datareader(command_topic, command_qos, this,
                                             fdds::StatusMask::data_available());
    if (commands == nullptr) refused("read", command_topic->get_name());
    // Not there (permissions written before it existed): the participant's announcements only.
    if (fdds::Topic* t = dp.create_topic(std::string(kBeaconTopic), info_topic->get_type_name(),
                                         fdds::TOPIC_QOS_DEFAULT)) {
      std::optional<FastDdsErrorLog> quiet;
      if (!options.participant.security_dir.empty()) quiet.emplace();
      beacon_writer = publisher->create_datawriter(t, writer_qos(TopicKind::kStreaming));
      beacon_reader = subscriber->create_datareader(t, reader_qos(TopicKind::kStreaming));
    }
  }

  // Secured, a refused endpoint is the permissions' doing (the one likely cause).
  [[noreturn]] void refused(const char* verb, const std::string& topic) const {
    if (options.participant.security_dir.empty())
      throw std::runtime_error(std::string("DDS: cannot create the ") + verb + "r of " + topic);
    throw SecurityError(std::string("not permitted to ") + verb + " " + topic +
                        " by the permissions in " + options.participant.security_dir +
                        "/permissions.p7s");
  }

  // Fast DDS's receive thread: the command's turn here and now when the turn mutex is free
  // (one wake-up less before its ack); else the bridge thread, in its turn, takes it (a ring
  // after its ticket: it looks again before it sleeps). try_lock, never lock: this thread must
  // not wait for the bridge thread, which may be waiting for a Fast DDS lock this one holds.
  void on_data_available(fdds::DataReader*) override {
    if (listener_turns.load() && turn_mutex.try_lock()) {
      std::lock_guard<std::mutex> l(turn_mutex, std::adopt_lock);
      if (listener_turns.load()) {
        const std::uint64_t n = take_commands();
        count([n](BridgeCounters& c) { c.commands_in_listener += n; });
        if (options.ack_observer != nullptr) options.ack_observer->on_turn();
        return;
      }
    }
    bell.ring();
  }

  template <class F>
  void count(F f) {
    std::lock_guard<std::mutex> l(counters_mutex);
    f(counters);
  }

  // Turn data: commands submitted whose loop ack has not come back yet.
  int in_flight = 0;

  void publish_ack(const protocol::CommandAck& a, const std::string& reason, bool from_loop) {
    // The journal and the counters hear of it before the client does (a client may act on its
    // ack at once).
    if (options.ack_observer != nullptr) options.ack_observer->on_ack(a, reason);
    if (from_loop && in_flight > 0) --in_flight;
    count([&](BridgeCounters& c) {
      ++c.acks_published;
      if (!a.accepted()) ++c.commands_refused;
      c.in_flight = static_cast<std::uint64_t>(in_flight);
    });
    jointd_msgs::CommandAck m = to_msg(a, reason);
    acks->write(&m);
  }

  void publish_loop_acks() {
    protocol::CommandAck ack;
    while (port.pop_ack(ack)) publish_ack(ack, daemon::describe(ack, port.info()), true);
  }

  void handle(const jointd_msgs::Command& m) {
    count([](BridgeCounters& c) { ++c.commands_received; });
    if (m.kind() == static_cast<std::uint8_t>(protocol::CommandKind::kSetParams)) {
      std::string why;
      if (std::optional<protocol::CommandAck> r =
              port.set_parameter(m.id(), m.param_name(), m.param_value(), why)) {
        r->state = last_state;
        publish_ack(*r, why.empty() ? daemon::describe(*r, port.info()) : why, false);
        return;
      }
      ++in_flight;
      return;
    }
    DecodedCommand d = from_msg(m, port.info());
    if (!d.command) {
      d.refusal.state = last_state;
      publish_ack(d.refusal, d.reason, false);
      return;
    }
    if (in_flight >= options.max_commands_in_flight) {
      // The loop's rings are not to overflow: an ack the loop could not queue would be lost.
      // A command that is wrong anyway is refused for what is wrong with it, not as busy.
      if (std::optional<protocol::CommandAck> r = daemon::check_command(*d.command, port.info())) {
        publish_ack(*r, daemon::describe(*r, port.info()), false);
        return;
      }
      protocol::CommandAck busy;
      busy.id = d.command->id;
      busy.code = protocol::AckCode::kBusy;
      busy.state = last_state;
      publish_ack(busy, daemon::describe(busy, port.info()), false);
      return;
    }
    if (std::optional<protocol::CommandAck> r = port.submit(*d.command)) {
      publish_ack(*r, daemon::describe(*r, port.info()), false);
      return;
    }
    ++in_flight;
  }

  // jointd/params: at start and after every change the loop took.
  void publish_params() {
    protocol::ParamList list;
    if (!port.parameters(list)) return;
    jointd_msgs::ParamList m = to_msg(list);
    params->write(&m);
  }

  void publish_status() {
    const protocol::ControllerInfo& ci = port.info();
    to_msg(snapshot, ci, status_msg);
    status->write(&status_msg);
    if (joint_states != nullptr) {
      to_joint_state(snapshot, ci, realtime_minus_loop_clock_ns(), joint_state_msg);
      joint_states->write(&joint_state_msg);
    }
    count([](BridgeCounters& c) { ++c.status_published; });
  }

  // Every command received, handled; the loop's acks published. Returns the commands taken.
  std::uint64_t take_commands() {
    std::uint64_t n = 0;
    fdds::SampleInfo si;
    while (commands->take_next_sample(&command_msg, &si) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (si.valid_data) {
        handle(command_msg);
        ++n;
      }
      publish_loop_acks();  // between commands too: in a flood they free room for the next ones
    }
    publish_loop_acks();
    publish_params();
    return n;
  }

  // One turn of the bridge thread. True if the loop had a new snapshot.
  bool spin_once() {
    // The loop's new snapshot first: it is what a client waits for the moment the loop rings
    // (status latency); the cycle's commands' acks and events follow within microseconds.
    const bool fresh = port.latest_status(snapshot);
    if (fresh) {
      snapshot_pending = true;
      last_state = static_cast<std::uint8_t>(snapshot.state);
    }
    const auto now = std::chrono::steady_clock::now();
    if (snapshot_pending && now >= next_status_due) {
      publish_status();
      snapshot_pending = false;
      if (options.max_status_rate_hz > 0)
        next_status_due =
            now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(1.0 / options.max_status_rate_hz));
    }
    take_commands();
    protocol::Event event;
    while (port.pop_event(event)) {
      jointd_msgs::Event m = to_msg(event, protocol::describe(event, port.info()));
      events->write(&m);
      count([](BridgeCounters& c) { ++c.events_published; });
    }
    drain_recorder(now, false);
    // A newcomer may have missed the first answers (presence.hpp, Reannouncer).
    reannouncer.poll(*participant, beacon_writer, beacon_reader, now);
    if (options.ack_observer != nullptr) options.ack_observer->on_turn();
    return fresh;
  }

  // Every sample the loop recorded goes into a batch; a batch is written when full or due. With
  // no client listening the samples are drained and let go (nobody is recording: no gap).
  void drain_recorder(std::chrono::steady_clock::time_point now, bool flush) {
    if (options.recorder == nullptr) return;
    protocol::RecordSample sample;
    while (options.recorder->pop(sample)) {
      if (record_batch.samples().empty()) record_flush_due = now + options.record_flush;
      append(sample, record_batch);
      if (record_batch.samples().size() >= kRecordBatchMax) publish_record();
    }
    if (!record_batch.samples().empty() && (flush || now >= record_flush_due)) publish_record();
  }

  void publish_record() {
    fdds::PublicationMatchedStatus matched;
    record->get_publication_matched_status(matched);
    if (matched.current_count > 0) {
      record_batch.batch(record_batches++);
      record_batch.dropped_in_loop(options.recorder->dropped());
      record_batch.realtime_minus_stamp_ns(realtime_minus_loop_clock_ns());
      const bool ok = record->write(&record_batch);
      const auto n = record_batch.samples().size();
      count([&](BridgeCounters& c) {
        if (ok)
          c.record_samples += n;
        else
          ++c.record_batches_failed;
      });
    }
    record_batch.samples().clear();
  }

  // How long the thread may sleep: until the held snapshot or the record batch is due; with the
  // loop's doorbell no longer (news rings it), without it one poll period.
  std::chrono::nanoseconds sleep_budget() const {
    const auto now = std::chrono::steady_clock::now();
    std::chrono::nanoseconds d = options.wake != nullptr ? std::chrono::nanoseconds(kIdleLook)
                                                         : std::chrono::nanoseconds(options.poll_period);
    if (snapshot_pending) d = std::min<std::chrono::nanoseconds>(d, next_status_due - now);
    if (!record_batch.samples().empty())
      d = std::min<std::chrono::nanoseconds>(d, record_flush_due - now);
    return d;
  }

  // Whether the ring expected at `at` brings a snapshot that is to be published then.
  bool worth_watching(std::chrono::steady_clock::time_point at) const {
    return options.max_status_rate_hz <= 0 || at + options.watch_window >= next_status_due;
  }

  // Sleeps until rung or `deadline`. With the loop's next deadline known (`expected`, see
  // BridgeOptions::watch_loop), it sleeps until that instant — the loop's own timer expiry — and
  // then watches for the loop's ring without sleeping, for at most watch_window.
  void sleep(std::uint32_t ticket, std::chrono::steady_clock::time_point deadline,
             std::optional<std::chrono::steady_clock::time_point> expected) {
    if (expected && worth_watching(*expected)) {
      const auto until = std::min(*expected + options.watch_window, deadline);
      if (*expected < until && until > std::chrono::steady_clock::now()) {
        if (bell.wait_until(ticket, *expected)) return;  // a command, or the loop early
        const auto t0 = std::chrono::steady_clock::now();
        const bool rung = bell.watch(ticket, until);
        const auto spent = std::chrono::steady_clock::now() - t0;
        count([&](BridgeCounters& c) {
          c.watch_ns += static_cast<std::uint64_t>(
              std::chrono::duration_cast<std::chrono::nanoseconds>(spent).count());
          ++(rung ? c.rings_watched : c.watches_missed);
        });
        if (rung) return;
      }
    }
    bell.wait_until(ticket, deadline);
  }

  void run() {
    // Watching: the sleep before a window must end when the loop's does, not up to the default
    // 50 µs of timer slack later.
    if (options.wake != nullptr && options.watch_loop)
      (void)prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    std::optional<std::chrono::steady_clock::time_point> expected;  // the loop's next ring
    while (!stopping.load(std::memory_order_relaxed)) {
      const std::uint32_t ticket = bell.ticket();  // before looking: no ring is slept through
      bool fresh = false;
      std::chrono::nanoseconds budget;
      {
        std::lock_guard<std::mutex> l(turn_mutex);
        fresh = spin_once();
        budget = sleep_budget();
      }
      // A new snapshot: the loop said when its next cycle starts.
      if (fresh && options.wake != nullptr && options.watch_loop) {
        const std::int64_t due = bell.next_due_ns();
        if (due > 0) expected = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(due));
      }
      sleep(ticket, std::chrono::steady_clock::now() + budget, expected);
    }
    std::lock_guard<std::mutex> l(turn_mutex);
    spin_once();  // what came in while stopping (acks, last events)
    drain_recorder(std::chrono::steady_clock::now(), true);
  }
};

DdsBridge::DdsBridge(protocol::ControllerPort& port, BridgeOptions options)
    : impl_(std::make_unique<Impl>(port, std::move(options))) {}

DdsBridge::~DdsBridge() {
  stop();
  // Readers first: no listener call may reach a half-destroyed Impl.
  impl_->participant.reset();
}

void DdsBridge::start() {
  if (impl_->thread.joinable()) return;
  impl_->stopping = false;
  jointd_msgs::ControllerInfo m = to_msg(impl_->port.info());
  impl_->info->write(&m);
  impl_->thread = std::thread([this] { impl_->run(); });
  impl_->listener_turns = true;
}

void DdsBridge::stop() {
  if (!impl_->thread.joinable()) return;
  {
    // Once this holds the mutex no listener turn runs, and none starts after it.
    std::lock_guard<std::mutex> l(impl_->turn_mutex);
    impl_->listener_turns = false;
  }
  impl_->stopping = true;
  impl_->bell.ring();
  impl_->thread.join();
}

BridgeCounters DdsBridge::counters() const {
  std::lock_guard<std::mutex> l(impl_->counters_mutex);
  return impl_->counters;
}

int DdsBridge::status_readers() const {
  fdds::PublicationMatchedStatus matched;
  impl_->status->get_publication_matched_status(matched);
  return matched.current_count;
}

eprosima::fastdds::dds::DomainParticipant& DdsBridge::participant() {
  return *impl_->participant;
}

}  // namespace jointd::dds
