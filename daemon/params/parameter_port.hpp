// jointd's port with live parameters: the controller's ControllerPort, plus set_parameter /
// parameters through LiveParameters (checked here, off the loop; applied by the loop between two
// cycles). Same thread rule as every port: one non-real-time thread calls it.
#pragma once

#include "daemon/controller.hpp"
#include "daemon/params/live_parameters.hpp"

namespace jointd::daemon {

class ParameterPort final : public protocol::ControllerPort {
 public:
  // Before the loop runs: the controller's configuration is the live parameters' start.
  explicit ParameterPort(Controller& controller)
      : controller_(controller), live_(controller.config()) {}

  const protocol::ControllerInfo& info() const override { return controller_.info(); }
  bool latest_status(protocol::Status& out) override { return controller_.latest_status(out); }
  bool pop_event(protocol::Event& out) override { return controller_.pop_event(out); }
  std::optional<protocol::CommandAck> submit(const protocol::Command& c) override {
    return controller_.submit(c);
  }
  bool pop_ack(protocol::CommandAck& out) override;
  std::optional<protocol::CommandAck> set_parameter(std::uint64_t id, std::string_view name,
                                                    std::string_view text,
                                                    std::string& why) override;
  bool parameters(protocol::ParamList& out) override { return live_.take_list(out); }

  const LiveParameters& live() const { return live_; }

 private:
  Controller& controller_;
  LiveParameters live_;
};

}  // namespace jointd::daemon
