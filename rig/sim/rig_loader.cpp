#include "rig/sim/rig_loader.hpp"

#include "config/diagnostics.hpp"
#include "config/robot_file.hpp"
#include "config/robot_loader.hpp"
#include "config/transmission_loader.hpp"
#include "config/yaml_node.hpp"

namespace jointd::rig {

namespace {

// `eds: FILE` relative to the robot file's folder; its problems (file:line) become this key's.
void read_eds(const DrivePlantConfig& entry, const config::RobotFile& f, RigDrive* d) {
  const std::string& path = entry.eds;
  if (path.empty()) return;
  const std::string file = path.front() == '/' || f.dir().empty() ? path : f.dir() + "/" + path;
  try {
    d->eds = std::make_shared<const config::Eds>(config::load_eds(file));
  } catch (const config::ConfigError& e) {
    std::string found;
    for (const config::Problem& p : e.problems()) found += (found.empty() ? "" : "; ") + p.str();
    f.diagnostics().add(entry.eds_at, "a valid EDS file", found);
  }
}

// The file's drives: plants: drives: entry over the drive's defaults.
void apply_entry(const DrivePlantConfig& e, const config::RobotFile& f, RigDrive* d) {
  if (e.kind == PlantKind::kElectric) d->motor = e.motor;
  if (e.kind == PlantKind::kHydraulic) {
    d->plant = RigDrive::Plant::kHydraulic;
    d->hydraulic = e.hydraulic;
  }
  if (e.current_loop) d->current_loop = *e.current_loop;
  d->load_torque = e.load_torque;
  d->max_torque = e.max_torque;
  d->position_p = e.position_p;
  d->velocity_p = e.velocity_p;
  d->velocity_i = e.velocity_i;
  d->encoder_noise = e.encoder_noise;
  read_eds(e, f, d);
}

RigConfig read_rig(const config::RobotFile& f) {
  RigConfig cfg;
  f.throw_if_any();  // the text did not parse
  const std::optional<config::YamlNode> canopen = f.section("canopen");
  if (!canopen) {
    f.diagnostics().add(1, 1, "canopen", "a 'canopen:' section naming the drives", "nothing");
    f.throw_if_any();
  }
  cfg.canopen = config::read_canopen(*canopen);
  if (f.section("joints")) cfg.model = config::read_robot_model(f.root());
  cfg.plants = read_plant_config(f.root(), cfg.model ? *cfg.model : kin::Model{});
  f.throw_if_any();
  if (cfg.model)
    if (const auto t = f.section("transmission")) {
      cfg.train = config::read_transmission(*t, *cfg.model);
      f.throw_if_any();
    }
  for (std::size_t b = 0; b < cfg.canopen.buses.size(); ++b)
    for (std::size_t k = 0; k < cfg.canopen.buses[b].nodes.size(); ++k) {
      RigDrive d;
      d.name = cfg.canopen.buses[b].nodes[k].name;
      d.bus = b;
      d.node = k;
      // Default plant: a motor whose continuous torque is the drive's rated torque.
      if (b < cfg.canopen.drives.size() && k < cfg.canopen.drives[b].size()) {
        const double rated = cfg.canopen.drives[b][k].scaling.rated_torque_nm;
        d.default_max_torque = 3.0 * rated;
        d.motor.current_limit = d.default_max_torque / d.motor.torque_constant;
      }
      cfg.drives.push_back(d);
    }
  if (cfg.plants) {
    cfg.step_s = cfg.plants->step;
    cfg.incremental_unreferenced = cfg.plants->incremental_unreferenced;
    for (const DrivePlantConfig& e : cfg.plants->drives) {
      RigDrive* d = nullptr;
      for (RigDrive& x : cfg.drives)
        if (x.name == e.name) d = &x;
      if (d) {
        apply_entry(e, f, d);
        continue;
      }
      std::string known;
      for (const RigDrive& x : cfg.drives) known += (known.empty() ? "" : ", ") + x.name;
      f.diagnostics().add(e.name_at, "the name of a drive in canopen: (" + known + ")", e.name);
    }
  }
  f.throw_if_any();
  cfg.file = f.diagnostics().file();
  return cfg;
}

}  // namespace

RigConfig load_rig(const std::string& file) {
  return read_rig(config::RobotFile::open(file));
}

RigConfig load_rig_string(const std::string& text, const std::string& name) {
  return read_rig(config::RobotFile::from_string(text, name));
}

}  // namespace jointd::rig
