// Records frames to pcap and/or candump files without ever blocking the sender: record() pushes
// into a lock-free SPSC ring and a writer thread does the file I/O. If the ring is full the frame
// is dropped and dropped() says how many were lost.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "drivers/can/bus.hpp"
#include "drivers/trace/candump_writer.hpp"
#include "drivers/trace/pcap_writer.hpp"
#include "drivers/util/spsc_ring.hpp"

namespace jointd::trace {

struct TraceOptions {
  std::string pcap_path;           // empty: no pcap
  std::string candump_path;        // empty: no candump log
  std::string interface = "can0";  // the interface name written in candump lines
  // Added to frame timestamps to give the file's times; with wall_clock, also CLOCK_REALTIME −
  // CLOCK_MONOTONIC as of each write (frames stamped by the monotonic clock, or by one that
  // time_offset_ns turns into it: wall-clock times that follow the wall clock's steps).
  std::int64_t time_offset_ns = 0;
  bool wall_clock = false;
};

class TraceRecorder {
 public:
  static constexpr std::size_t kRingCapacity = 8192;

  TraceRecorder();
  ~TraceRecorder();
  TraceRecorder(const TraceRecorder&) = delete;
  TraceRecorder& operator=(const TraceRecorder&) = delete;

  // Opens the files and starts the writer thread (configuration time).
  bool start(const TraceOptions& options, std::string* error);
  // Real-time safe: never blocks, never allocates. False if the frame was dropped.
  // One producer thread only.
  bool record(const can::CanFrame& frame);
  // Writes everything queued, stops the thread and closes the files.
  void stop();

  std::uint64_t recorded() const { return recorded_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t written() const { return written_.load(std::memory_order_relaxed); }
  bool running() const { return thread_.joinable(); }

  // Test hook: hold the writer thread so a producer can fill the ring. writer_paused() is true
  // once the writer has seen the pause (no drain is running or will run until it is lifted).
  void pause_writer(bool paused) { paused_.store(paused, std::memory_order_release); }
  bool writer_paused() const { return pause_seen_.load(std::memory_order_acquire); }

 private:
  void run();
  void drain();

  TraceOptions options_;
  PcapWriter pcap_;
  CandumpWriter candump_;
  std::unique_ptr<util::SpscRing<can::CanFrame, kRingCapacity>> ring_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, paused_{false}, pause_seen_{false};
  std::atomic<std::uint64_t> recorded_{0}, dropped_{0}, written_{0};
};

// A Bus decorator that records every frame sent and received through it.
class TracingBus final : public can::Bus {
 public:
  TracingBus(can::Bus& inner, TraceRecorder& recorder) : inner_(inner), recorder_(recorder) {}
  can::BusResult send(const can::CanFrame& frame) override {
    const can::BusResult r = inner_.send(frame);
    if (r == can::BusResult::kOk) recorder_.record(frame);
    return r;
  }
  can::BusResult flush() override { return inner_.flush(); }
  can::BusResult receive(can::CanFrame& out, std::int64_t now_ns) override {
    const can::BusResult r = inner_.receive(out, now_ns);
    if (r == can::BusResult::kOk) recorder_.record(out);
    return r;
  }
  bool set_filters(std::span<const can::CanFilter> filters) override {
    return inner_.set_filters(filters);
  }
  can::BusState state() const override { return inner_.state(); }
  const can::BusCounters& counters() const override { return inner_.counters(); }
  std::string_view name() const override { return inner_.name(); }
  bool fd_enabled() const override { return inner_.fd_enabled(); }
  int wait_fd() const override { return inner_.wait_fd(); }

 private:
  can::Bus& inner_;
  TraceRecorder& recorder_;
};

}  // namespace jointd::trace
