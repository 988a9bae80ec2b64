#include "rig/node/arm_axes.hpp"

namespace jointd::rig {

ArmAxes::ArmAxes(ArmPlant& plant, ArmPlantState state)
    : plant_(plant), state_(std::move(state)), n_(plant.model->nq) {
  for (int i = 0; i < n_; ++i) {
    views_[static_cast<std::size_t>(i)].owner = this;
    views_[static_cast<std::size_t>(i)].index = i;
  }
  holding_currents(plant_, state_.q, command_);  // start in equilibrium until the drives act
  measure_all();
}

void ArmAxes::View::step(const AxisCommand& c, double) {
  auto& amp = owner->command_.amplifier[static_cast<std::size_t>(index)];
  const DcMotorParams& m = owner->plant_.axes[static_cast<std::size_t>(index)].motor;
  if (c.enabled) {
    amp.mode = AmplifierMode::kCurrent;
    amp.value = torque_to_current(m, c.torque);
  } else {
    // Amplifier off, holding brake closed (as a real arm's drive does), so the arm stays up.
    amp.mode = AmplifierMode::kVoltage;
    amp.value = 0.0;
  }
  owner->command_.brake[static_cast<std::size_t>(index)] = c.brake || locked_;
}

void ArmAxes::measure_all() {
  for (int i = 0; i < n_; ++i) {
    const ArmAxisMeasurement a = measure_axis(plant_, state_, i);
    const double kt = plant_.axes[static_cast<std::size_t>(i)].motor.torque_constant;
    views_[static_cast<std::size_t>(i)].measured_ = {a.motor_angle, a.motor_velocity,
                                                     kt * a.current};
  }
}

void ArmAxes::advance(double h) {
  if (result_ == PlantResult::kOk) result_ = arm_plant_advance(plant_, state_, command_, h);
  measure_all();
}

}  // namespace jointd::rig
