// jointd's DDS edge across two processes, as jointctl meets jointd: a stand-in daemon
// (tests/daemon/dds dds_bridge_helper: DdsBridge on a fake controller writing a snapshot every
// 2 ms, no rate cap) in a child process, the client here.
//   BM_CommandRoundTrip: jointd/command written -> its jointd/command_ack taken (enable; the fake
//                        loop acks inside submit(), so this is DDS both ways and the bridge's
//                        turn in its command listener); in_listener_pct: the commands the
//                        listener took itself
//   BM_BareRoundTrip:    its reference: a bare command writer -> the helper's bare reader, whose
//                        listener answers in Fast DDS's receive thread -> a bare ack reader here
//                        (bench/bare_command, bench/bare_ack; jointd/command's and
//                        jointd/command_ack's QoS), waited for the client's way
//   BM_BareRoundTripBestEffort: the same best effort both ways (bench/bare_command_be,
//                        bench/bare_ack_be): what Fast DDS's reliability costs a round trip
//   BM_StatusLatency:    snapshot written into the port (CLOCK_MONOTONIC stamp) and the bridge's
//                        doorbell rung -> jointd/status sample taken here; watched_pct: the
//                        rings the bridge saw while watching, watch_cpu_pct: the CPU that
//                        watching costs (of one CPU), helper_cpu_pct: the whole helper's CPU
//   BM_BareLatency:      the reference: the same snapshot written by the helper's loop thread on
//                        a bare Fast DDS writer (bench/bare_status, same type and QoS) -> taken
//                        here by a bare reader the same way; the two streams alternate (1 ms
//                        apart) in the same helper and run, so both see the same load
// Run: bench_dds --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (JOINTD_BENCH_DDS_POLL_US=N: no doorbell, the bridge polls every N µs — the old way;
//  JOINTD_BENCH_DDS_NO_WATCH=1: the bridge sleeps until rung, no watching)
// (JOINTD_BENCH_DDS_SECURITY=DIR: secured, DIR made by scripts/security-init.sh, the helper as
//  DIR/jointd, the client as DIR/operator; BM_BareLatency is skipped: no bench/* permissions)
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "drivers/util/clock.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/dds/topics.hpp"
#include "protocol/idl/jointd_msgsPubSubTypes.h"
#include "tests/support/subprocess.hpp"
#include "tools/dds_client.hpp"

namespace {

namespace protocol = jointd::protocol;
namespace tools = jointd::tools;
namespace test = jointd::test;
namespace dds = jointd::dds;

// JOINTD_BENCH_DDS_PROFILE=FILE: every participant (helper, client, bare pair) from that Fast
// DDS profile instead of the built-in loopback UDP one, e.g. a shared-memory transport.
std::string profile() {
  const char* p = std::getenv("JOINTD_BENCH_DDS_PROFILE");
  return p != nullptr ? p : "";
}

struct Remote {
  int domain = 1 + static_cast<int>(getpid() % 9);  // 1..9: the tests use 10..99
  std::unique_ptr<test::Subprocess> helper;
  std::unique_ptr<tools::DdsClient> client;
  Remote() {
    std::vector<std::string> args{std::to_string(domain), "--no-rate-cap"};
    if (const char* poll = std::getenv("JOINTD_BENCH_DDS_POLL_US")) {
      args.push_back("--poll-us");
      args.push_back(poll);
    }
    if (std::getenv("JOINTD_BENCH_DDS_NO_WATCH") != nullptr) args.push_back("--no-watch");
    const char* security = std::getenv("JOINTD_BENCH_DDS_SECURITY");
    if (security != nullptr) {
      args.push_back("--security");
      args.push_back(std::string(security) + "/jointd");
    }
    if (!profile().empty()) {
      args.push_back("--dds-profile");
      args.push_back(profile());
    }
    helper = std::make_unique<test::Subprocess>(DDS_BRIDGE_HELPER_PATH, args);
    if (helper->read_line(std::chrono::seconds(10)) != std::optional<std::string>("ready"))
      throw std::runtime_error("dds_bridge_helper did not start");
    dds::ParticipantOptions o;
    o.domain_id = domain;
    if (security != nullptr) o.security_dir = std::string(security) + "/operator";
    o.profile_file = profile();
    client = std::make_unique<tools::DdsClient>(o);
    if (!client->wait_ready_for_commands(tools::Clock::now() + std::chrono::seconds(10)))
      throw std::runtime_error("no answer from dds_bridge_helper");
  }
  // The helper's "counters" line as numbers (empty if it does not answer).
  std::map<std::string, double> counters() {
    std::map<std::string, double> m;
    if (!helper->write_stdin("counters\n")) return m;
    const std::optional<std::string> line = helper->read_line(std::chrono::seconds(2));
    if (!line) return m;
    std::istringstream words(*line);
    for (std::string w; words >> w;) {
      const auto eq = w.find('=');
      if (eq != std::string::npos) m[w.substr(0, eq)] = std::stod(w.substr(eq + 1));
    }
    return m;
  }
};

Remote& remote() {
  static Remote r;
  return r;
}

std::int64_t monotonic_ns() { return jointd::util::monotonic_now_ns(); }

void BM_CommandRoundTrip(benchmark::State& state) {
  Remote& r = remote();
  protocol::Command c;
  c.kind = protocol::CommandKind::kEnable;
  std::uint64_t lost = 0;
  const auto before = r.counters();
  for (auto _ : state) {
    c.id = tools::fresh_command_id();
    r.client->send(dds::to_msg(c));
    if (!r.client->wait_ack(c.id, tools::Clock::now() + std::chrono::seconds(2))) ++lost;
  }
  const auto after = r.counters();
  state.counters["lost"] = static_cast<double>(lost);
  if (!before.empty() && !after.empty())
    state.counters["in_listener_pct"] =
        100.0 * (after.at("commands_in_listener") - before.at("commands_in_listener")) /
        static_cast<double>(state.iterations());
}
BENCHMARK(BM_CommandRoundTrip)->Unit(benchmark::kMicrosecond)->Iterations(300);

namespace fdds = eprosima::fastdds::dds;

// The bare pairs are not in the secured permissions (bench/* topics): skipped when secured.
bool secured(benchmark::State& state) {
  if (std::getenv("JOINTD_BENCH_DDS_SECURITY") == nullptr) return false;
  state.SkipWithError("secured: the reference pair runs unsecured only");
  return true;
}

// The reference pair's reader: its own participant in this process, the client's way of waiting
// (wait_for_unread_message, then take).
struct BareReader {
  dds::ParticipantPtr participant;
  fdds::DataReader* reader = nullptr;
  BareReader() {
    dds::ParticipantOptions o;
    o.domain_id = remote().domain;
    o.name = "bench_bare_reader";
    o.profile_file = profile();
    participant = dds::create_participant(o);
    fdds::TypeSupport ts(new jointd_msgs::StatusPubSubType());
    ts.register_type(participant.get());
    fdds::Topic* t = participant->create_topic("bench/bare_status", ts.get_type_name(),
                                               fdds::TOPIC_QOS_DEFAULT);
    fdds::Subscriber* sub = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    reader = sub->create_datareader(t, dds::reader_qos(dds::TopicKind::kStreaming));
    if (reader == nullptr) throw std::runtime_error("bare reader");
  }
  bool next(jointd_msgs::Status& out, tools::Clock::time_point deadline) {
    for (;;) {
      fdds::SampleInfo si;
      while (reader->take_next_sample(&out, &si) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        if (si.valid_data) return true;
      if (tools::Clock::now() >= deadline) return false;
      reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    }
  }
};

BareReader& bare() {
  static BareReader b;
  return b;
}

// The reference round trip's endpoints, on the bare reader's participant; `best_effort`: the
// helper's best-effort pair instead (jointd's QoS, reliability aside).
struct BareEcho {
  fdds::DataWriter* commands = nullptr;
  fdds::DataReader* acks = nullptr;
  explicit BareEcho(bool best_effort = false) {
    const std::string suffix = best_effort ? "_be" : "";
    fdds::DomainParticipant& p = *bare().participant;
    fdds::TypeSupport command_type(new jointd_msgs::CommandPubSubType());
    command_type.register_type(&p);
    fdds::TypeSupport ack_type(new jointd_msgs::CommandAckPubSubType());
    ack_type.register_type(&p);
    fdds::Topic* ct = p.create_topic("bench/bare_command" + suffix, command_type.get_type_name(),
                                     fdds::TOPIC_QOS_DEFAULT);
    fdds::Topic* at = p.create_topic("bench/bare_ack" + suffix, ack_type.get_type_name(),
                                     fdds::TOPIC_QOS_DEFAULT);
    fdds::DataReaderQos rq = dds::reader_qos(dds::TopicKind::kAcks);
    fdds::DataWriterQos wq = dds::writer_qos(dds::TopicKind::kCommands);
    if (best_effort) {
      rq.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
      rq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      wq.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    }
    acks = p.create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(at, rq);
    commands = p.create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(ct, wq);
    if (commands == nullptr || acks == nullptr) throw std::runtime_error("bare echo");
    // Matched both ways before timing starts.
    const auto deadline = tools::Clock::now() + std::chrono::seconds(10);
    for (;;) {
      fdds::PublicationMatchedStatus w;
      fdds::SubscriptionMatchedStatus r;
      commands->get_publication_matched_status(w);
      acks->get_subscription_matched_status(r);
      if (w.current_count > 0 && r.current_count > 0) break;
      if (tools::Clock::now() > deadline) throw std::runtime_error("bare echo: not matched");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  // The ack of `id`, or false by the deadline.
  bool wait(std::uint64_t id, tools::Clock::time_point deadline) {
    jointd_msgs::CommandAck a;
    for (;;) {
      fdds::SampleInfo si;
      while (acks->take_next_sample(&a, &si) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        if (si.valid_data && a.id() == id) return true;
      if (tools::Clock::now() >= deadline) return false;
      acks->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    }
  }
};

void bare_round_trips(benchmark::State& state, BareEcho& e) {
  jointd_msgs::Command c;
  std::uint64_t lost = 0;
  for (auto _ : state) {
    c.id(tools::fresh_command_id());
    e.commands->write(&c);
    if (!e.wait(c.id(), tools::Clock::now() + std::chrono::seconds(2))) ++lost;
  }
  state.counters["lost"] = static_cast<double>(lost);
}

void BM_BareRoundTrip(benchmark::State& state) {
  remote();
  if (secured(state)) return;
  static BareEcho e;
  bare_round_trips(state, e);
}
BENCHMARK(BM_BareRoundTrip)->Unit(benchmark::kMicrosecond)->Iterations(300);

// What Fast DDS's reliability costs the bare round trip: the same, best effort both ways (a
// lost command would go unanswered; jointd's topics stay reliable).
void BM_BareRoundTripBestEffort(benchmark::State& state) {
  remote();
  if (secured(state)) return;
  static BareEcho e(true);
  bare_round_trips(state, e);
}
BENCHMARK(BM_BareRoundTripBestEffort)->Unit(benchmark::kMicrosecond)->Iterations(300);

template <class Next>
void measure_latency(benchmark::State& state, Next next) {
  jointd_msgs::Status s;
  // Drop what queued up before timing starts.
  while (next(s, tools::Clock::now())) {
  }
  std::vector<double> us;
  us.reserve(1000);
  for (auto _ : state) {
    if (!next(s, tools::Clock::now() + std::chrono::seconds(2))) {
      state.SkipWithError("no status within 2 s");
      break;
    }
    const double t = static_cast<double>(monotonic_ns() - s.stamp_ns()) * 1e-9;
    state.SetIterationTime(t);
    us.push_back(t * 1e6);
  }
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
  state.counters["max_us"] = us.back();
}

void BM_StatusLatency(benchmark::State& state) {
  Remote& r = remote();
  const auto before = r.counters();
  measure_latency(state, [&](jointd_msgs::Status& s, tools::Clock::time_point d) {
    return r.client->next_status(s, d);
  });
  const auto after = r.counters();
  if (before.empty() || after.empty()) return;
  const auto d = [&](const char* k) { return after.at(k) - before.at(k); };
  const double wall = d("wall_ns");
  state.counters["watch_cpu_pct"] = 100.0 * d("watch_ns") / wall;
  state.counters["helper_cpu_pct"] = 100.0 * d("cpu_ns") / wall;
  const double windows = d("rings_watched") + d("watches_missed");
  state.counters["watched_pct"] = windows > 0 ? 100.0 * d("rings_watched") / windows : 0;
}
BENCHMARK(BM_StatusLatency)->Unit(benchmark::kMicrosecond)->UseManualTime()->Iterations(1000);

void BM_BareLatency(benchmark::State& state) {
  remote();
  if (secured(state)) return;
  BareReader& b = bare();
  measure_latency(state, [&](jointd_msgs::Status& s, tools::Clock::time_point d) {
    return b.next(s, d);
  });
}
BENCHMARK(BM_BareLatency)->Unit(benchmark::kMicrosecond)->UseManualTime()->Iterations(1000);

// Both streams in one loop, sample by sample: a jointd/status sample, then the bare sample the
// helper writes half a period later, and so on — each arrives while it is waited for, and the
// two see the same moment's load. ratio_p50: the status p50 over the bare pair's p50, the
// figure the issue asks about (within 10 %: ratio_p50 <= 1.10).
void BM_StatusVsBare(benchmark::State& state) {
  Remote& r = remote();
  if (secured(state)) return;
  BareReader& b = bare();
  jointd_msgs::Status s;
  // In phase: each reader's queue emptied just after the other's sample was taken (its own next
  // sample is then half a period away); a sample found there had waited, and is not counted.
  std::uint64_t out_of_phase = 0;
  const auto drain_status = [&] {
    while (r.client->next_status(s, tools::Clock::now())) ++out_of_phase;
  };
  const auto drain_bare = [&] {
    while (b.next(s, tools::Clock::now())) ++out_of_phase;
  };
  if (!r.client->next_status(s, tools::Clock::now() + std::chrono::seconds(2))) {
    state.SkipWithError("no status within 2 s");
    return;
  }
  drain_status();
  drain_bare();
  out_of_phase = 0;
  std::vector<double> status_us, bare_us;
  status_us.reserve(1000);
  bare_us.reserve(1000);
  const auto latency_us = [&] { return static_cast<double>(monotonic_ns() - s.stamp_ns()) * 1e-3; };
  for (auto _ : state) {
    if (!b.next(s, tools::Clock::now() + std::chrono::seconds(2))) {
      state.SkipWithError("no bare sample within 2 s");
      break;
    }
    bare_us.push_back(latency_us());
    drain_status();
    if (!r.client->next_status(s, tools::Clock::now() + std::chrono::seconds(2))) {
      state.SkipWithError("no status within 2 s");
      break;
    }
    status_us.push_back(latency_us());
    drain_bare();
  }
  state.counters["out_of_phase"] = static_cast<double>(out_of_phase);
  if (status_us.empty() || bare_us.empty()) return;
  const auto p = [](std::vector<double>& v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  state.counters["status_p50_us"] = p(status_us, 0.5);
  state.counters["bare_p50_us"] = p(bare_us, 0.5);
  state.counters["status_p99_us"] = p(status_us, 0.99);
  state.counters["bare_p99_us"] = p(bare_us, 0.99);
  state.counters["ratio_p50"] = state.counters["status_p50_us"] / state.counters["bare_p50_us"];
}
BENCHMARK(BM_StatusVsBare)->Unit(benchmark::kMicrosecond)->Iterations(1000);

}  // namespace

BENCHMARK_MAIN();
