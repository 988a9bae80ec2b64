#include "rig/node/hydraulic_arm_axes.hpp"

namespace jointd::rig {

HydraulicArmAxes::HydraulicArmAxes(HydraulicArmPlant& plant, HydraulicArmState state)
    : plant_(plant), nominal_(plant.axes), state_(std::move(state)), n_(plant.model->nq) {
  for (int i = 0; i < n_; ++i) {
    views_[static_cast<std::size_t>(i)].owner = this;
    views_[static_cast<std::size_t>(i)].index = i;
  }
}

void HydraulicArmAxes::View::step(const AxisCommand& c, double) {
  const auto k = static_cast<std::size_t>(index);
  const HydraulicServoParams& p = owner->nominal_[k];
  owner->command_.valve[k] =
      valve_command_under(faults, p, c.enabled ? c.torque : 0.0, owner->state_.spool[k]);
  owner->plant_.axes[k].supply_pressure = supply_pressure_under(faults, p);
}

AxisMeasurement HydraulicArmAxes::View::measure() const {
  const auto k = static_cast<std::size_t>(index);
  // "Torque" of a cylinder, as HydraulicAxis reports it: the valve command it runs with.
  return {owner->state_.q[index], owner->state_.qd[index], owner->command_.valve[k]};
}

bool HydraulicArmAxes::View::hydraulic(HydraulicReadings* out) const {
  const auto k = static_cast<std::size_t>(index);
  const HydraulicServoParams& p = owner->nominal_[k];
  out->spool = p.spool_max > 0 ? owner->state_.spool[k] / p.spool_max : 0.0;
  out->supply_pressure = supply_pressure_under(faults, p);
  out->nominal_supply_pressure = p.supply_pressure;
  return true;
}

void HydraulicArmAxes::advance(double h) {
  if (result_ == PlantResult::kOk) result_ = hydraulic_arm_advance(plant_, state_, command_, h);
}

}  // namespace jointd::rig
