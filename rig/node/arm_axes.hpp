// Drive nodes sharing one coupled plant: rig/plants' ArmPlant (rigid-body arm + flexsplines +
// DC motors). Each node gets axis(i), a view that takes the node's torque command (→ amplifier
// current command) and reports motor angle, velocity and torque; the rig advances the arm once
// per step after every node has set its command (Rig::add_shared_plant), so all axes move
// together. Allocation-free after construction.
#pragma once

#include <array>
#include <memory>

#include "rig/node/axis_plant.hpp"
#include "rig/plants/arm_plant.hpp"

namespace jointd::rig {

// A plant several nodes drive; advanced by the rig after the nodes' step.
class SharedPlant {
 public:
  virtual ~SharedPlant() = default;
  virtual void advance(double h) = 0;
};

class ArmAxes final : public SharedPlant {
 public:
  // The plant (and its model) must outlive this.
  ArmAxes(ArmPlant& plant, ArmPlantState state);
  AxisPlant& axis(int i) { return views_[static_cast<std::size_t>(i)]; }
  int size() const { return n_; }
  void advance(double h) override;
  const ArmPlantState& state() const { return state_; }
  bool brake_engaged(int i) const { return command_.brake[static_cast<std::size_t>(i)]; }
  PlantResult last_result() const { return result_; }

 private:
  class View final : public AxisPlant {
   public:
    void step(const AxisCommand& command, double h) override;
    AxisMeasurement measure() const override { return measured_; }
    void set_locked(bool locked) override { locked_ = locked; }  // stuck brake / locked rotor
    bool locked_ = false;
    ArmAxes* owner = nullptr;
    int index = 0;
    AxisMeasurement measured_;
  };
  void measure_all();

  ArmPlant& plant_;
  ArmPlantState state_;
  ArmCommand command_;
  std::array<View, kMaxJoints> views_{};
  int n_ = 0;
  PlantResult result_ = PlantResult::kOk;
};

}  // namespace jointd::rig
