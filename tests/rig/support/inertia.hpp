// The simplest plant a rig drive node can drive: a rigid inertia with viscous friction,
// τ = J ω̇ + b ω, integrated semi-implicitly; it delivers exactly the torque commanded. Used by
// the rig's node tests and by the drivers' protocol tests (their slave is a rig node on one).
#pragma once

#include "rig/node/axis_plant.hpp"

namespace jointd::test {

class Inertia final : public rig::AxisPlant {
 public:
  explicit Inertia(double inertia = 1e-4, double damping = 1e-4) : j_(inertia), b_(damping) {}
  void step(const rig::AxisCommand& c, double h) override {
    torque_ = c.enabled ? c.torque : 0.0;
    if (locked_) {
      velocity_ = 0;
      return;
    }
    velocity_ = (velocity_ * j_ + h * torque_) / (j_ + h * b_);
    position_ += h * velocity_;
  }
  rig::AxisMeasurement measure() const override { return {position_, velocity_, torque_}; }
  void set_locked(bool l) override { locked_ = l; }
  double position_ = 0, velocity_ = 0, torque_ = 0;

 private:
  double j_, b_;
  bool locked_ = false;
};

}  // namespace jointd::test
