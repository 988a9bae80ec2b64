// An in-memory ControllerPort for the DDS tests: the test plays the controller (pushes
// snapshots, events and loop acks, looks at what was submitted). Unlike the real port it takes
// a mutex: the test thread and the bridge thread both touch it, and nothing here is real time.
#pragma once

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "daemon/command_check.hpp"
#include "protocol/controller_port.hpp"
#include "tests/protocol/test_values.hpp"

namespace jointd::test {

class FakePort : public protocol::ControllerPort {
 public:
  explicit FakePort(protocol::ControllerInfo info = three_joint_info()) : info_(std::move(info)) {}
  ~FakePort() override { stop_ticking(); }

  // A "loop" writing `current()` as a new snapshot every `period` (sequence and stamp advance).
  void start_ticking(std::chrono::milliseconds period) {
    ticking_ = true;
    ticker_ = std::thread([this, period] {
      while (ticking_) {
        {
          std::lock_guard<std::mutex> l(m_);
          ++current_.sequence;
          current_.stamp_ns += std::chrono::nanoseconds(period).count();
          status_ = current_;
        }
        std::this_thread::sleep_for(period);
      }
    });
  }
  // Writes current() as the newest snapshot (for a loop driven from outside); false once
  // close() was called.
  bool publish_current() {
    std::lock_guard<std::mutex> l(m_);
    if (closed_) return false;
    status_ = current_;
    return true;
  }
  void close() {
    std::lock_guard<std::mutex> l(m_);
    closed_ = true;
  }
  void stop_ticking() {
    ticking_ = false;
    if (ticker_.joinable()) ticker_.join();
  }
  template <class F>
  void update_current(F f) {
    std::lock_guard<std::mutex> l(m_);
    f(current_);
  }

  const protocol::ControllerInfo& info() const override { return info_; }

  bool latest_status(protocol::Status& out) override {
    std::lock_guard<std::mutex> l(m_);
    if (!status_) return false;
    out = *status_;
    status_.reset();
    return true;
  }
  bool pop_event(protocol::Event& out) override { return pop(events_, out); }
  bool pop_ack(protocol::CommandAck& out) override { return pop(acks_, out); }

  // As the real port: shape check, then queued (the test decides what the "loop" answers).
  std::optional<protocol::CommandAck> submit(const protocol::Command& c) override {
    std::function<void(const protocol::Command&)> hook;
    {
      std::lock_guard<std::mutex> l(m_);
      submitted_.push_back(c);
      hook = on_submit_;
    }
    if (auto r = daemon::check_command(c, info_)) return r;
    if (hook) hook(c);
    return std::nullopt;
  }

  void push_status(const protocol::Status& s) {
    std::lock_guard<std::mutex> l(m_);
    status_ = s;
  }
  void push_event(const protocol::Event& e) { push(events_, e); }
  void push_ack(const protocol::CommandAck& a) { push(acks_, a); }
  // Called (on the bridge thread) for every command that passed the shape check.
  void on_submit(std::function<void(const protocol::Command&)> f) {
    std::lock_guard<std::mutex> l(m_);
    on_submit_ = std::move(f);
  }
  std::vector<protocol::Command> submitted() const {
    std::lock_guard<std::mutex> l(m_);
    return submitted_;
  }

 private:
  template <class T>
  bool pop(std::deque<T>& q, T& out) {
    std::lock_guard<std::mutex> l(m_);
    if (q.empty()) return false;
    out = q.front();
    q.pop_front();
    return true;
  }
  template <class T>
  void push(std::deque<T>& q, const T& v) {
    std::lock_guard<std::mutex> l(m_);
    q.push_back(v);
  }

  protocol::ControllerInfo info_;
  mutable std::mutex m_;
  protocol::Status current_ = numbered_status(0);
  bool closed_ = false;
  std::atomic<bool> ticking_{false};
  std::thread ticker_;
  std::optional<protocol::Status> status_;
  std::deque<protocol::Event> events_;
  std::deque<protocol::CommandAck> acks_;
  std::vector<protocol::Command> submitted_;
  std::function<void(const protocol::Command&)> on_submit_;
};

// A loop that accepts every command and finishes every move at once: the ack, the arm at the
// target in the next snapshots, then the motion-finished event (as a real controller reports it).
inline void accept_everything(FakePort& port) {
  port.on_submit([&port](const protocol::Command& c) {
    protocol::CommandAck a;
    a.id = c.id;
    a.code = protocol::AckCode::kAccepted;
    a.state = static_cast<std::uint8_t>(protocol::ControllerState::kActive);
    port.push_ack(a);
    if (c.kind != protocol::CommandKind::kMoveJoints) return;
    std::int64_t stamp = 0;
    port.update_current([&](protocol::Status& s) {
      s.last_command_id = c.id;
      s.motion = protocol::MotionState::kIdle;
      for (int j = 0; j < c.dofs; ++j) s.joints[j].position = c.positions[j];
      s.stamp_ns += 1;  // a new loop time: the snapshot of that time shows the arm at the target
      stamp = s.stamp_ns;
    });
    protocol::Event e;
    e.stamp_ns = stamp;
    e.kind = protocol::EventKind::kMotionFinished;
    e.command_id = c.id;
    port.push_event(e);
  });
}

// A domain id of its own for every call in this run (pid-derived base), so parallel runs and
// leftovers of a killed run do not meet. 10..99: their RTPS ports (7400 + 250 d ...) stay below
// Linux's ephemeral range (32768+), where another socket could already hold them.
inline int unique_domain() {
  static std::atomic<int> next{0};
  return 10 + static_cast<int>((static_cast<unsigned>(getpid()) * 7u + next++) % 90u);
}

}  // namespace jointd::test
