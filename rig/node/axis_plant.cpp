#include "rig/node/axis_plant.hpp"

#include <algorithm>

namespace jointd::rig {

void DcMotorAxis::step(const AxisCommand& command, double h) {
  AmplifierCommand amp;
  amp.mode = AmplifierMode::kCurrent;
  amp.value = command.enabled ? torque_to_current(motor_, command.torque) : 0.0;
  if (!command.enabled) {
    // Amplifier off: no voltage, the armature current decays through the free-wheel path.
    amp.mode = AmplifierMode::kVoltage;
    amp.value = 0.0;
    state_.electrical.integrator = 0.0;
  }
  if (locked_) {
    // Stuck brake: the rotor does not turn whatever the current does.
    const double angle = state_.angle;
    dc_motor_axis_step(motor_, loop_, state_, amp, load_, h);
    state_.angle = angle;
    state_.velocity = 0.0;
    return;
  }
  dc_motor_axis_step(motor_, loop_, state_, amp, load_, h);
}

AxisMeasurement DcMotorAxis::measure() const {
  return {state_.angle, state_.velocity, motor_.torque_constant * state_.electrical.current};
}

void HydraulicAxis::step(const AxisCommand& command, double h) {
  HydraulicServoInput in;
  in.valve_command =
      valve_command_under(faults_, params_, command.enabled ? command.torque : 0.0, state_.spool);
  last_command_ = in.valve_command;
  const double y = state_.position;
  HydraulicServoParams p = params_;
  p.supply_pressure = supply_pressure_under(faults_, params_);
  hydraulic_servo_step(p, state_, in, h);
  if (locked_) {
    state_.position = y;
    state_.velocity = 0.0;
  }
}

bool HydraulicAxis::hydraulic(HydraulicReadings* out) const {
  out->spool = params_.spool_max > 0 ? state_.spool / params_.spool_max : 0.0;
  out->supply_pressure = supply_pressure_under(faults_, params_);
  out->nominal_supply_pressure = params_.supply_pressure;
  return true;
}

AxisMeasurement HydraulicAxis::measure() const {
  // "Torque" of a cylinder: the valve command it runs with (per unit).
  return {state_.position, state_.velocity, last_command_};
}

}  // namespace jointd::rig
