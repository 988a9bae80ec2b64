#include "rig/plants/plant_loader.hpp"

#include <cstdint>
#include <limits>

#include "config/robot_file.hpp"
#include "config/robot_loader.hpp"

namespace jointd::rig {
namespace {

using config::MapReader;
using config::YamlNode;

DcMotorParams read_motor(const YamlNode& n) {
  MapReader m(n);
  DcMotorParams p;
  p.resistance = m.required("resistance").positive();
  p.inductance = m.required("inductance").non_negative();
  p.torque_constant = m.required("torque_constant").positive();
  p.back_emf_constant = m.required("back_emf_constant").non_negative();
  p.rotor_inertia = m.required("rotor_inertia").positive();
  if (auto f = m.optional("viscous_friction")) p.viscous_friction = f->non_negative();
  p.current_limit = m.required("current_limit").positive();
  p.voltage_limit = m.required("voltage_limit").positive();
  m.finish();
  return p;
}

// A motor-shaft encoder counts per revolution; a hydraulic axis' linear scale on the piston
// counts per metre, so its key says so. Each kind's key on the other kind is refused by name
// (hydraulic2.yaml once said counts_per_rev for counts per metre).
// per_metre null: a motor-shaft encoder (counts per revolution, into the result); else a
// linear scale (counts per metre, into *per_metre).
EncoderParams read_encoder(const YamlNode& n, std::int64_t* per_metre) {
  MapReader m(n);
  EncoderParams e;
  const bool linear = per_metre != nullptr;
  const char* other = linear ? "counts_per_rev" : "counts_per_metre";
  if (auto wrong = m.optional(other)) {
    wrong->problem(linear ? "'counts_per_metre' (a hydraulic axis' encoder is a linear scale on "
                            "the piston: counts per metre)"
                          : "'counts_per_rev' (an electric axis' encoder is on the motor shaft: "
                            "counts per revolution)",
                   linear ? "'counts_per_rev'" : "'counts_per_metre'");
  } else {
    const std::int64_t counts = m.required(linear ? "counts_per_metre" : "counts_per_rev")
                                    .integer(1, std::int64_t{1} << 40);
    (linear ? *per_metre : e.counts_per_rev) = counts;
  }
  if (auto s = m.optional("noise_counts")) e.noise_counts = s->non_negative();
  if (auto s = m.optional("seed"))
    e.seed = static_cast<std::uint64_t>(s->integer(0, std::numeric_limits<std::int64_t>::max()));
  m.finish();
  return e;
}

CurrentLoopParams read_current_loop(const YamlNode& n) {
  MapReader cl(n);
  CurrentLoopParams p;
  p.kp = cl.required("kp").non_negative();
  p.ki = cl.required("ki").non_negative();
  cl.finish();
  return p;
}

HydraulicServoParams read_hydraulic(const YamlNode& n) {
  MapReader m(n);
  HydraulicServoParams p;
  p.supply_pressure = m.required("supply_pressure").positive();
  if (auto v = m.optional("tank_pressure")) p.tank_pressure = v->non_negative();
  p.valve_coefficient = m.required("valve_coefficient").positive();
  p.spool_max = m.required("spool_max").positive();
  if (auto v = m.optional("spool_time_constant")) p.spool_time_constant = v->non_negative();
  p.bulk_modulus = m.required("bulk_modulus").positive();
  p.piston_area = m.required("piston_area").positive();
  p.stroke = m.required("stroke").positive();
  p.dead_volume = m.required("dead_volume").positive();
  if (auto v = m.optional("leakage")) p.leakage = v->non_negative();
  p.mass = m.required("mass").positive();
  if (auto v = m.optional("viscous_friction")) p.viscous_friction = v->non_negative();
  if (auto v = m.optional("coulomb_friction")) p.coulomb_friction = v->non_negative();
  if (auto v = m.optional("friction_velocity")) p.friction_velocity = v->positive();
  if (auto v = m.optional("laminar_pressure")) p.laminar_pressure = v->positive();
  if (p.tank_pressure >= p.supply_pressure) {
    m.required("tank_pressure")
        .problem("tank_pressure < supply_pressure", std::to_string(p.tank_pressure));
  }
  m.finish();
  return p;
}

AxisPlantConfig read_axis(const YamlNode& n, const kin::Model& model, std::size_t index) {
  MapReader m(n);
  AxisPlantConfig a;
  const YamlNode joint = m.required("joint");
  a.joint = joint.string();
  if (index < model.joints.size() && !joint.is_missing() && a.joint != model.joints[index].name) {
    joint.problem(
        "the name of joint " + std::to_string(index + 1) + " (" + model.joints[index].name + ")",
        a.joint);
  }
  const bool electric = m.has("motor");
  const bool hydraulic = m.has("hydraulic");
  if (electric == hydraulic) {
    n.problem("exactly one of motor: (electric drive) or hydraulic: (servo valve + cylinder)",
              electric ? "both" : "neither");
  }
  if (auto e = m.optional("encoder"))
    a.encoder = read_encoder(*e, hydraulic && !electric ? &a.counts_per_metre : nullptr);
  if (hydraulic) {
    a.kind = PlantKind::kHydraulic;
    a.hydraulic = read_hydraulic(m.required("hydraulic"));
    if (index < model.joints.size() && model.joints[index].type != kin::JointType::kPrismatic) {
      m.required("hydraulic")
          .problem("a prismatic joint (the cylinder drives it directly)", "a revolute joint");
    }
  } else if (electric) {
    a.kind = PlantKind::kElectric;
    a.electric.motor = read_motor(m.required("motor"));
    if (auto c = m.optional("current_loop")) a.electric.current_loop = read_current_loop(*c);
    {
      MapReader f(m.required("flexspline"));
      a.electric.flexspline.stiffness = f.required("stiffness").positive();
      a.electric.flexspline.damping = f.required("damping").non_negative();
      const YamlNode r = f.required("ratio");
      a.electric.flexspline.ratio = r.number();
      if (!r.is_missing() && a.electric.flexspline.ratio == 0.0) r.problem("a non-zero ratio", "0");
      f.finish();
    }
    if (auto p = m.optional("position_loop")) {
      MapReader pl(*p);
      a.position_gain = pl.required("kp").positive();
      pl.finish();
    }
    a.electric.encoder = a.encoder;
  }
  m.finish();
  return a;
}

PlantConfig load_impl(const config::RobotFile& f, kin::Model* model_out) {
  PlantConfig config;
  if (f.parsed()) {
    const YamlNode r = f.root();
    const kin::Model model = config::read_robot_model(r);
    std::optional<PlantConfig> c = read_plant_config(r, model);
    if (c && !c->axes.empty()) {
      config = std::move(*c);
    } else if (f.diagnostics().empty()) {
      r.problem(c ? "drives: plants: axes: (the arm's plants, one per joint)"
                  : "a drives: plants: section (rig plant parameters)",
                "none");
    }
    if (model_out) *model_out = model;
  }
  f.throw_if_any();
  return config;
}

// One drives: plants: drives: entry. Its name and EDS path are checked by the rig (against the
// canopen: drives, relative to the file), so their marks are kept.
DrivePlantConfig read_drive(const YamlNode& n) {
  MapReader m(n);
  DrivePlantConfig d;
  if (!m.valid()) return d;
  const YamlNode name = m.required("name");
  d.name = name.string();
  d.name_at = name.mark();
  const bool electric = m.has("motor");
  const bool hydraulic = m.has("hydraulic");
  if (electric && hydraulic)
    n.problem("at most one of motor: (a DC motor) or hydraulic: (servo valve + cylinder)", "both");
  if (electric) {
    d.kind = PlantKind::kElectric;
    d.motor = read_motor(m.required("motor"));
  } else if (hydraulic) {
    d.kind = PlantKind::kHydraulic;
    d.hydraulic = read_hydraulic(m.required("hydraulic"));
  }
  if (auto c = m.optional("current_loop")) d.current_loop = read_current_loop(*c);
  if (auto v = m.optional("load_torque")) d.load_torque = v->number();
  if (auto v = m.optional("max_torque")) d.max_torque = v->positive();
  if (auto loops = m.optional("loops")) {
    MapReader lm(*loops);
    if (auto v = lm.optional("position_p")) d.position_p = v->non_negative();
    if (auto v = lm.optional("velocity_p")) d.velocity_p = v->non_negative();
    if (auto v = lm.optional("velocity_i")) d.velocity_i = v->non_negative();
    lm.finish();
  }
  if (auto v = m.optional("encoder_noise")) d.encoder_noise = v->non_negative();
  if (auto e = m.optional("eds")) {
    d.eds = e->string();
    d.eds_at = e->mark();
  }
  m.finish();
  return d;
}

}  // namespace

std::optional<PlantConfig> read_plant_config(const YamlNode& root, const kin::Model& model) {
  if (root.is_map() && root.raw()["rig"]) {
    YamlNode(root.raw()["rig"], "rig", root.diagnostics())
        .problem(
            "the rig's settings under drives: plants: (step, incremental_encoders, drives: "
            "with motor: keys as the axes' — docs/robot-description.md)",
            "a top-level rig: section");
  }
  if (!root.is_map() || !root.raw()["drives"]) return std::nullopt;
  const YAML::Node drives = root.raw()["drives"];
  if (!drives.IsMap() || !drives["plants"]) return std::nullopt;
  const YamlNode plants(drives["plants"], "drives.plants", root.diagnostics());
  MapReader m(plants);
  PlantConfig c;
  if (auto s = m.optional("substep")) c.substep = s->number_in(1e-6, 1e-2);
  if (auto b = m.optional("balancer")) c.balancer = b->boolean();
  if (auto s = m.optional("step")) c.step = s->number_in(1e-6, 0.01);
  if (auto e = m.optional("incremental_encoders"))
    c.incremental_unreferenced = e->choice({"homed", "unreferenced"}) == 1;
  if (auto list = m.optional("drives"))
    for (const YamlNode& d : list->elements()) c.drives.push_back(read_drive(d));
  if (auto axes = m.optional("axes")) {
    const std::vector<YamlNode> list = axes->elements();
    if (list.size() != model.joints.size()) {
      axes->problem(std::to_string(model.joints.size()) + " axes (one per joint)",
                    std::to_string(list.size()));
    }
    for (std::size_t k = 0; k < list.size(); ++k) c.axes.push_back(read_axis(list[k], model, k));
  }
  m.finish();
  return c;
}

PlantConfig load_plant_config(const std::string& file, kin::Model* model_out) {
  return load_impl(config::RobotFile::open(file), model_out);
}

PlantConfig load_plant_config_from_string(const std::string& text, const std::string& name,
                                          kin::Model* model_out) {
  return load_impl(config::RobotFile::from_string(text, name), model_out);
}

void apply_plant_config(const PlantConfig& config, ArmPlant& plant) {
  plant.substep = config.substep;
  plant.balancer = config.balancer;
  for (std::size_t k = 0; k < config.axes.size() && k < plant.axes.size(); ++k) {
    if (config.axes[k].kind == PlantKind::kElectric) plant.axes[k] = config.axes[k].electric;
  }
}

void apply_plant_config(const PlantConfig& config, HydraulicArmPlant& plant) {
  plant.substep = config.substep;
  for (std::size_t k = 0; k < config.axes.size() && k < plant.axes.size(); ++k) {
    if (config.axes[k].kind == PlantKind::kHydraulic) plant.axes[k] = config.axes[k].hydraulic;
  }
}

}  // namespace jointd::rig
