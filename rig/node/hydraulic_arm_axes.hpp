// Valve nodes sharing one hydraulic arm (rig/plants/hydraulic_arm.hpp: cylinders driving a chain
// under gravity, so the lift carries the reach). Each node gets axis(i): a view that takes the
// node's valve command (−1..1 of full spool) and reports piston position and velocity and the
// valve's readings (spool, supply pressure); the rig advances the arm once per step after every
// node has set its command (Rig::add_shared_plant). The rig's valve faults (stuck spool, lost
// supply, saturation) act per axis. Allocation-free after construction.
#pragma once

#include <array>

#include "rig/node/arm_axes.hpp"
#include "rig/node/axis_plant.hpp"
#include "rig/plants/hydraulic_arm.hpp"

namespace jointd::rig {

class HydraulicArmAxes final : public SharedPlant {
 public:
  // The plant (and its model) must outlive this.
  HydraulicArmAxes(HydraulicArmPlant& plant, HydraulicArmState state);
  AxisPlant& axis(int i) { return views_[static_cast<std::size_t>(i)]; }
  int size() const { return n_; }
  void advance(double h) override;
  const HydraulicArmState& state() const { return state_; }
  PlantResult last_result() const { return result_; }

 private:
  class View final : public AxisPlant {
   public:
    void step(const AxisCommand& command, double h) override;
    AxisMeasurement measure() const override;
    bool hydraulic(HydraulicReadings* out) const override;
    void set_valve_saturated(bool s) override { faults.saturated = s; }
    void set_spool_stuck(bool s) override { faults.stuck = s; }
    void set_supply_lost(bool s) override { faults.supply_lost = s; }
    HydraulicArmAxes* owner = nullptr;
    int index = 0;
    ValveFaults faults;
  };

  HydraulicArmPlant& plant_;
  std::array<HydraulicServoParams, kMaxJoints> nominal_{};  // as configured (faults change P_s)
  HydraulicArmState state_;
  HydraulicArmCommand command_;
  std::array<View, kMaxJoints> views_{};
  int n_ = 0;
  PlantResult result_ = PlantResult::kOk;
};

}  // namespace jointd::rig
