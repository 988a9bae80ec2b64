// The journal (stderr) side of a running jointd: a ControllerPort that also writes every event
// as the bridge drains it (so the journal and DDS clients see the same events, from one
// reader), and the command journal, told every command's outcome by the DDS bridge.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>

#include "daemon/dds/bridge.hpp"
#include "protocol/controller_port.hpp"

namespace jointd::daemon {

class LoggingPort final : public protocol::ControllerPort {
 public:
  // Event times are printed in seconds since origin_ns (the daemon's start).
  LoggingPort(protocol::ControllerPort& inner, std::FILE* log, std::int64_t origin_ns = 0)
      : inner_(inner), log_(log), origin_ns_(origin_ns) {}
  const protocol::ControllerInfo& info() const override { return inner_.info(); }
  bool latest_status(protocol::Status& out) override { return inner_.latest_status(out); }
  bool pop_event(protocol::Event& out) override;
  std::optional<protocol::CommandAck> submit(const protocol::Command& c) override {
    return inner_.submit(c);
  }
  bool pop_ack(protocol::CommandAck& out) override { return inner_.pop_ack(out); }
  std::optional<protocol::CommandAck> set_parameter(std::uint64_t id, std::string_view name,
                                                    std::string_view text,
                                                    std::string& why) override {
    return inner_.set_parameter(id, name, text, why);
  }
  bool parameters(protocol::ParamList& out) override { return inner_.parameters(out); }

 private:
  protocol::ControllerPort& inner_;
  std::FILE* log_;
  std::int64_t origin_ns_;
};

// Every command's outcome in the journal, one line each ("jointd: command 17 accepted",
// "jointd: command 18 refused (wrong_state): move_joints is not possible in state inactive"),
// but per kind of outcome (accepted, or each refusal code) at most `lines_per_window` lines in
// a window of `window_ns`; the rest are counted and summed up in one line when the window is
// over: "jointd: ... and 312 more refusals of kind busy". So a flood costs a few lines a second,
// and the lines plus the folded counts are every outcome.
class CommandJournal final : public dds::AckObserver {
 public:
  struct Limits {
    int lines_per_window = 20;
    std::int64_t window_ns = 1'000'000'000;
  };
  CommandJournal(std::FILE* log, Limits limits);
  explicit CommandJournal(std::FILE* log) : CommandJournal(log, Limits{}) {}

  // AckObserver (the bridge thread), on CLOCK_MONOTONIC.
  void on_ack(const protocol::CommandAck& ack, const std::string& reason) override;
  void on_turn() override;

  // The same with the time given (tests).
  void record(const protocol::CommandAck& ack, const std::string& reason, std::int64_t now_ns);
  // Writes the summary of every window that is over at now_ns.
  void flush(std::int64_t now_ns);
  // Writes every summary still held (at exit).
  void flush_all();

  std::uint64_t outcomes() const { return outcomes_; }  // lines written + folded

 private:
  struct Kind {
    std::int64_t window_start_ns = 0;
    int lines = 0;             // written in this window
    std::uint64_t folded = 0;  // counted, not written, in this window
  };
  static constexpr std::size_t kKinds = 16;  // AckCode values (uint8) below this, the rest share
  void summarize(std::size_t kind);          // the folded count's line, and a fresh window

  std::FILE* log_;
  Limits limits_;
  std::array<Kind, kKinds> kinds_{};
  std::uint64_t outcomes_ = 0;
};

}  // namespace jointd::daemon
