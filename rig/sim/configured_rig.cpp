#include "rig/sim/configured_rig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rig/plants/plant_loader.hpp"
#include "rig/sim/default_plant.hpp"
#include "rig/sim/eds_node.hpp"

namespace jointd::rig {

ConfiguredRig::~ConfiguredRig() = default;

namespace {

// Whether every joint (or its motor) has a drive named for it, all on one bus.
bool drives_cover_arm(const RigConfig& c, const kin::Model& m,
                      const transmission::Transmission* t) {
  std::optional<std::size_t> bus;
  for (int j = 0; j < m.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const std::string motor = t && k < t->motors.size() ? t->motors[k].name : std::string();
    bool found = false;
    for (const RigDrive& d : c.drives)
      if (d.name == m.joints[k].name || (!motor.empty() && d.name == motor)) {
        if (bus && *bus != d.bus) return false;
        bus = d.bus;
        found = true;
      }
    if (!found) return false;
  }
  return true;
}

}  // namespace

void ConfiguredRig::step(double dt) {
  if (rigs_.size() == 1) {
    rigs_[0]->step(dt);
    return;
  }
  const double sub = config_.step_s;
  const auto n = std::max<std::int64_t>(1, std::llround(dt / sub));
  for (std::int64_t i = 0; i < n; ++i)
    for (auto& r : rigs_) r->step(sub);
}

double ConfiguredRig::cycle() const {
  return config_.canopen.cycle_rate_hz > 0 ? 1.0 / config_.canopen.cycle_rate_hz : 0.002;
}

ConfiguredRig::ConfiguredRig(const std::string& file, const std::vector<can::Bus*>& buses,
                             const std::vector<FaultSpec>& faults)
    : ConfiguredRig(load_rig(file), buses, faults) {}

ConfiguredRig::ConfiguredRig(RigConfig config, const std::vector<can::Bus*>& buses,
                             const std::vector<FaultSpec>& faults)
    : config_(std::move(config)) {
  const std::string& file = config_.file;
  if (buses.size() != config_.canopen.buses.size())
    throw std::invalid_argument(std::to_string(config_.canopen.buses.size()) +
                                " buses configured, " + std::to_string(buses.size()) + " given");
  // A robot description with `drives: plants:` gives one coupled arm plant (ArmAxes) for the
  // drives named after its joints; other drives keep their single-axis plants. Without it, the
  // arm plant is derived from the file (rig/sim/default_plant.hpp) when a drive on one bus is
  // named for every joint (or motor).
  std::optional<PlantConfig> arm_config;
  std::optional<transmission::Transmission> train;
  bool any_valve = false;
  for (const auto& bus_valves : config_.canopen.valves)
    for (const auto& v : bus_valves) any_valve = any_valve || v.has_value();
  std::optional<PlantConfig> hydraulic_config;
  if (config_.model) arm_model_ = *config_.model;
  if (config_.plants && !config_.plants->axes.empty()) {
    arm_config = config_.plants;
    std::size_t hydraulic = 0;
    for (const auto& a : arm_config->axes) hydraulic += a.kind == PlantKind::kHydraulic;
    if (hydraulic == arm_config->axes.size()) {
      hydraulic_config = std::move(arm_config);
      arm_config.reset();
      notes_.push_back("hydraulic arm plant: the file's drives: plants:");
    } else if (hydraulic > 0) {
      throw std::invalid_argument(
          "drives: plants: mixes electric and hydraulic axes; the rig couples all-electric or "
          "all-hydraulic arms only (a mixed arm: give each drive its plant in drives: plants: "
          "drives:)");
    } else {
      train = config_.train;
      notes_.push_back("arm plant: the file's drives: plants:");
    }
  } else if (config_.model && any_valve) {
    notes_.push_back(
        "valves on the bus and no drives: plants: axes: every drive turns its own plant "
        "(drives: plants: drives:)");
  } else if (config_.model) {
    train = config_.train;
    if (drives_cover_arm(config_, arm_model_, train ? &*train : nullptr)) {
      arm_config = derive_plant_config(arm_model_, train ? &*train : nullptr, notes_);
    } else {
      notes_.push_back(
          "no drives: plants: and not every joint has a drive on one bus: each drive turns a "
          "bare motor (drives: plants: drives: sizes them)");
      train.reset();
    }
  }
  if (hydraulic_config) {
    hydraulic_plant_ = std::make_unique<HydraulicArmPlant>(arm_model_);
    apply_plant_config(*hydraulic_config, *hydraulic_plant_);
    hydraulic_plant_->substep = hydraulic_config->substep;
    hydraulic_axes_ = std::make_unique<HydraulicArmAxes>(
        *hydraulic_plant_,
        make_hydraulic_arm_state(*hydraulic_plant_, VectorJ::Zero(arm_model_.nq)));
  }
  if (arm_config) {
    arm_plant_ = std::make_unique<ArmPlant>(arm_model_);
    apply_plant_config(*arm_config, *arm_plant_);
    arm_plant_->substep = arm_config->substep;
    // The motors turn the joints through the file's drive train (ball screws, couplings), as
    // the controller assumes.
    if (train) {
      drive_train_ = std::make_unique<transmission::Transmission>(*train);
      arm_plant_->transmission = drive_train_.get();
    }
    arm_axes_ = std::make_unique<ArmAxes>(
        *arm_plant_, make_arm_state(*arm_plant_, VectorJ::Zero(arm_model_.nq)));
  }
  // A drive belongs to arm axis i when it is named for joint i or for motor i.
  const auto arm_axis_of = [&](const std::string& name) -> int {
    if (!arm_config) return -1;
    for (std::size_t i = 0; i < arm_config->axes.size(); ++i) {
      if (arm_config->axes[i].joint == name) return static_cast<int>(i);
      if (drive_train_ && i < drive_train_->motors.size() && drive_train_->motors[i].name == name)
        return static_cast<int>(i);
    }
    return -1;
  };

  // The joint a valve is named for, on the hydraulic arm.
  const auto hydraulic_axis_of = [&](const std::string& name) -> int {
    if (!hydraulic_config) return -1;
    for (std::size_t i = 0; i < hydraulic_config->axes.size(); ++i)
      if (hydraulic_config->axes[i].joint == name) return static_cast<int>(i);
    return -1;
  };

  int arm_bus = -1;
  bool hydraulic_shared = false;
  for (std::size_t b = 0; b < config_.canopen.buses.size(); ++b) {
    const auto& bc = config_.canopen.buses[b];
    rigs_.push_back(std::make_unique<Rig>(*buses[b], RigOptions{config_.step_s, 1 + b}));
    Rig& rig = *rigs_.back();
    const auto& valves = config_.canopen.valves[b];
    // Encoder nodes of the valves' transducers: served after their valve, on its plant.
    const auto transducer_of = [&](std::uint8_t id) -> std::optional<std::size_t> {
      for (std::size_t k = 0; k < valves.size(); ++k)
        if (valves[k] && valves[k]->transducer.source == cia408::TransducerSource::kNode &&
            valves[k]->transducer.node == id)
          return k;
      return std::nullopt;
    };
    std::vector<std::pair<std::uint8_t, AxisPlant*>> valve_plants;  // node id → its cylinder
    // A node of another profile than CiA 402 (a valve, an encoder): the file's device type.
    const auto profile_node = [](const canopen::NodeConfig& node, std::uint32_t device_type,
                                 const char* what) {
      DriveNodeOptions o;
      o.node = node.id;
      o.device_type = node.expected_device_type.value_or(device_type);
      o.device_name = std::string("jointsim ") + what + " " + node.name;
      o.serial = node.id;
      o.cia402 = false;
      return o;
    };
    for (const RigDrive& d : config_.drives) {
      if (d.bus != b) continue;
      const auto& node = bc.nodes[d.node];
      if (transducer_of(node.id)) continue;
      if (const auto& vc = valves[d.node]) {
        DriveNodeOptions o = profile_node(node, 0x00010198, "valve");
        ValveDeviceOptions vo;
        vo.scaling = vc->scaling;
        vo.transducer = vc->transducer.source == cia408::TransducerSource::kValve;
        o.valve = vo;
        if (const int axis = hydraulic_axis_of(node.name); axis >= 0) {
          valve_plants.emplace_back(node.id, &hydraulic_axes_->axis(axis));
          rig.add_node(o, hydraulic_axes_->axis(axis));
          if (!hydraulic_shared) {
            rig.add_shared_plant(*hydraulic_axes_);
            hydraulic_shared = true;
          }
          continue;
        }
        if (d.plant != RigDrive::Plant::kHydraulic)
          throw std::invalid_argument(
              "valve " + node.name + " (node " + std::to_string(node.id) +
              ") needs a cylinder: name it for a joint of drives: plants: axes: (all hydraulic) or "
              "give it drives: plants: drives: - hydraulic:");
        auto plant = std::make_unique<HydraulicAxis>(d.hydraulic);
        valve_plants.emplace_back(node.id, plant.get());
        rig.add_node(o, std::move(plant));
        continue;
      }
      const auto& dc = config_.canopen.drives[b][d.node];
      DriveNodeOptions o;
      o.node = node.id;
      o.device_name = "jointsim " + node.name;
      o.serial = node.id;
      o.counts_per_rev =
          static_cast<std::int64_t>(std::llround(dc.scaling.counts_per_rad * 2 * std::numbers::pi));
      o.velocity_units_per_rad_s = dc.scaling.velocity_units_per_rad_s;
      o.rated_torque_nm = dc.scaling.rated_torque_nm;
      o.max_torque_nm = d.max_torque.value_or(d.default_max_torque);
      o.position_loop.pgain = d.position_p.value_or(kDefaultPositionP);
      o.velocity_loop.pgain = d.velocity_p.value_or(kDefaultVelocityP);
      o.velocity_loop.igain = d.velocity_i.value_or(kDefaultVelocityI);
      o.encoder.noise_counts = d.encoder_noise;
      o.encoder.seed = node.id;
      if (d.eds) apply_eds(*d.eds, &o);  // drives: plants: drives: - eds: (rig/sim/eds_node.hpp)
      if (const int axis = arm_axis_of(node.name); axis >= 0) {
        // Loops the file does not give sized on the rotor (the arm behind the flexspline is seen
        // through i²); the file's own values win.
        const auto& m = arm_plant_->axes[static_cast<std::size_t>(axis)].motor;
        o.max_torque_nm = d.max_torque.value_or(m.torque_constant * m.current_limit);
        o.velocity_loop.pgain = d.velocity_p.value_or(200.0 * m.rotor_inertia);
        o.velocity_loop.igain = d.velocity_i.value_or(20.0 * o.velocity_loop.pgain);
        o.position_loop.pgain = d.position_p.value_or(30.0);
        // `transmission: motors: - encoder: {type: incremental, home_position: φ}` with
        // `drives: plants: incremental_encoders: unreferenced`: the drive counts from an unknown
        // value until homed; its index pulse is at the home mark φ.
        if (config_.incremental_unreferenced && drive_train_ &&
            static_cast<std::size_t>(axis) < drive_train_->motors.size()) {
          const transmission::Encoder& e =
              drive_train_->motors[static_cast<std::size_t>(axis)].encoder;
          if (e.kind == transmission::EncoderKind::kIncremental) {
            o.encoder.incremental = true;
            o.encoder.index_angle = e.offset;
          }
        }
        rig.add_node(o, arm_axes_->axis(axis));
        // The arm is advanced once per step by the first bus' rig that has one of its drives;
        // drives on other buses act on their axes of the same plant (step the buses' rigs in
        // turn, substep by substep: InProcessRig::step).
        if (arm_bus < 0) {
          arm_bus = static_cast<int>(b);
          rig.add_shared_plant(*arm_axes_);
        }
        continue;
      }
      std::unique_ptr<AxisPlant> plant;
      if (d.plant == RigDrive::Plant::kHydraulic)
        plant = std::make_unique<HydraulicAxis>(d.hydraulic);
      else
        plant = std::make_unique<DcMotorAxis>(d.motor, d.current_loop, d.load_torque);
      rig.add_node(o, std::move(plant));
    }
    for (const RigDrive& d : config_.drives) {
      if (d.bus != b) continue;
      const auto& node = bc.nodes[d.node];
      const auto k = transducer_of(node.id);
      if (!k) continue;
      AxisPlant* cylinder = nullptr;
      for (const auto& [id, p] : valve_plants)
        if (id == bc.nodes[*k].id) cylinder = p;
      DriveNodeOptions o = profile_node(node, 0x00010196, "transducer");
      o.position_encoder = valves[*k]->scaling;
      rig.add_node(o, *cylinder);
    }
  }
  // Faults name nodes; each goes to the bus that has the node (wire faults to every bus).
  for (const FaultSpec& f : faults) {
    bool placed = false;
    for (auto& rig : rigs_) {
      if (f.node == 0 || rig->find_node(f.node)) {
        rig->add_fault(f);
        placed = true;
      }
    }
    if (!placed)
      throw std::invalid_argument("fault '" + f.text + "': no node " + std::to_string(f.node) +
                                  " in " + file);
  }
}

}  // namespace jointd::rig
