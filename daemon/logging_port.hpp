// A ControllerPort that also writes every event to a log stream (stderr → the journal) as the
// bridge drains it, so the journal and DDS clients see the same events, from one reader.
#pragma once

#include <cstdint>
#include <cstdio>

#include "daemon/api/controller_port.hpp"

namespace jointd::daemon {

class LoggingPort final : public ControllerPort {
 public:
  // Event times are printed in seconds since origin_ns (the daemon's start).
  LoggingPort(ControllerPort& inner, std::FILE* log, std::int64_t origin_ns = 0)
      : inner_(inner), log_(log), origin_ns_(origin_ns) {}
  const ControllerInfo& info() const override { return inner_.info(); }
  bool latest_status(Status& out) override { return inner_.latest_status(out); }
  bool pop_event(Event& out) override;
  std::optional<CommandAck> submit(const Command& c) override;
  bool pop_ack(CommandAck& out) override;

 private:
  ControllerPort& inner_;
  std::FILE* log_;
  std::int64_t origin_ns_;
};

}  // namespace jointd::daemon
