// A ControllerPort that also writes every event to a log stream (stderr → the journal) as the
// bridge drains it, so the journal and DDS clients see the same events, from one reader.
#pragma once

#include <cstdio>

#include "daemon/api/controller_port.hpp"

namespace jointd::daemon {

class LoggingPort final : public ControllerPort {
 public:
  LoggingPort(ControllerPort& inner, std::FILE* log) : inner_(inner), log_(log) {}
  const ControllerInfo& info() const override { return inner_.info(); }
  bool latest_status(Status& out) override { return inner_.latest_status(out); }
  bool pop_event(Event& out) override;
  std::optional<CommandAck> submit(const Command& c) override;
  bool pop_ack(CommandAck& out) override;

 private:
  ControllerPort& inner_;
  std::FILE* log_;
};

}  // namespace jointd::daemon
