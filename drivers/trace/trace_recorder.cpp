#include "drivers/trace/trace_recorder.hpp"

#include <chrono>

#include "drivers/util/clock.hpp"

namespace jointd::trace {

TraceRecorder::TraceRecorder()
    : ring_(std::make_unique<util::SpscRing<can::CanFrame, kRingCapacity>>()) {}

TraceRecorder::~TraceRecorder() {
  stop();
}

bool TraceRecorder::start(const TraceOptions& options, std::string* error) {
  stop();
  options_ = options;
  if (options.pcap_path.empty() && options.candump_path.empty()) {
    if (error) *error = "trace: neither a pcap nor a candump path given";
    return false;
  }
  if (!options.pcap_path.empty() && !pcap_.open(options.pcap_path, error)) return false;
  if (!options.candump_path.empty() &&
      !candump_.open(options.candump_path, options.interface, error)) {
    pcap_.close();
    return false;
  }
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
  return true;
}

bool TraceRecorder::record(const can::CanFrame& frame) {
  recorded_.fetch_add(1, std::memory_order_relaxed);
  if (!ring_->push(frame)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;
}

void TraceRecorder::drain() {
  can::CanFrame f;
  std::uint64_t n = 0;
  const std::int64_t offset =
      options_.time_offset_ns + (options_.wall_clock ? util::realtime_minus_monotonic_ns() : 0);
  while (ring_->pop(f)) {
    const std::int64_t t = f.timestamp_ns + offset;
    if (pcap_.is_open()) pcap_.write(f, t);
    if (candump_.is_open()) candump_.write(f, t);
    ++n;
  }
  if (n) {
    written_.fetch_add(n, std::memory_order_relaxed);
    pcap_.flush();
    candump_.flush();
  }
}

void TraceRecorder::run() {
  while (!stop_.load(std::memory_order_acquire)) {
    const bool paused = paused_.load(std::memory_order_acquire);
    if (!paused) drain();
    pause_seen_.store(paused, std::memory_order_release);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  drain();
}

void TraceRecorder::stop() {
  if (thread_.joinable()) {
    paused_.store(false);
    stop_.store(true, std::memory_order_release);
    thread_.join();
  }
  pcap_.close();
  candump_.close();
}

}  // namespace jointd::trace
