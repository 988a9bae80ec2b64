// The rig a robot file describes: per CANopen bus a Rig with the file's drives as CiA 402 nodes,
// the drives named after the arm's joints (or motors) sharing one coupled arm plant (the chain's
// dynamics through the file's transmission), the others on single-axis plants; faults placed
// on the bus that has their node. Used by jointsim and by jointd's in-process rig.
// A node with a `valve:` key is a CiA 408 valve: on a file whose `drives: plants:` are all
// hydraulic the valves named after joints share one hydraulic arm (HydraulicArmAxes: the
// cylinders drive the chain under gravity); otherwise each valve drives its own cylinder from
// `drives: plants: drives: - hydraulic:` (a mixed arm: valves and CiA 402 drives side by side, each
// on its own plant). A valve whose transducer is a separate node makes that node a CiA 406
// encoder watching the valve's cylinder.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"
#include "rig/node/arm_axes.hpp"
#include "rig/node/hydraulic_arm_axes.hpp"
#include "rig/plants/arm_plant.hpp"
#include "rig/sim/fault.hpp"
#include "rig/sim/rig.hpp"
#include "rig/sim/rig_loader.hpp"

namespace jointd::rig {

class ConfiguredRig {
 public:
  // The rig of a file read by load_rig (the caller opens config.canopen.buses first).
  // `buses`: one per canopen bus, in order, not owned. Throws std::invalid_argument naming what
  // does not fit (a fault's node, hydraulic arm axes, arm drives split over buses).
  ConfiguredRig(RigConfig config, const std::vector<can::Bus*>& buses,
                const std::vector<FaultSpec>& faults = {});
  // Reads the file (config::ConfigError on a bad one), then as above.
  ConfiguredRig(const std::string& config_file, const std::vector<can::Bus*>& buses,
                const std::vector<FaultSpec>& faults = {});
  ~ConfiguredRig();

  std::size_t bus_count() const { return rigs_.size(); }
  Rig& rig(std::size_t b) { return *rigs_[b]; }
  // Advances every bus' rig by dt. An arm split over buses (puma560_1khz): the rigs take their
  // substeps in turn, so the drives on every bus act on the shared arm plant within one substep
  // of each other (stepping one bus' rig a whole period while the other's waits would let the
  // arm move that long on the other drives' stale torques).
  void step(double dt);
  const RigConfig& config() const { return config_; }
  // 1 / canopen.cycle_rate (0.002 when the file gives none).
  double cycle() const;
  // The coupled arm (null when the drives turn bare motors: not every joint has a drive).
  const ArmAxes* arm() const { return arm_axes_.get(); }
  // The hydraulic arm (null unless every plant of drives: plants: is hydraulic): true pistons.
  const HydraulicArmAxes* hydraulic_arm() const { return hydraulic_axes_.get(); }
  // Where the plants came from (the file's drives: plants:, or derived from it), for the journal.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  RigConfig config_;
  kin::Model arm_model_;
  std::unique_ptr<transmission::Transmission> drive_train_;
  std::unique_ptr<ArmPlant> arm_plant_;
  std::unique_ptr<ArmAxes> arm_axes_;
  std::unique_ptr<HydraulicArmPlant> hydraulic_plant_;
  std::unique_ptr<HydraulicArmAxes> hydraulic_axes_;
  std::vector<std::unique_ptr<Rig>> rigs_;
  std::vector<std::string> notes_;
};

}  // namespace jointd::rig
