#include "rig/sim/default_plant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "kinematics/data.hpp"
#include "kinematics/mass_matrix.hpp"
#include "kinematics/rnea.hpp"
#include "kinematics/transmission/transmission_limits.hpp"

namespace jointd::rig {
namespace {

// Joint positions the plant is sized over: the centre of the joint box, q = 0 where it lies
// inside, and the box' corners (all of them up to 6 joints, else every joint at one end).
std::vector<VectorJ> sample_poses(const kin::Model& m) {
  const int n = m.nq;
  VectorJ lo(n), hi(n), mid(n);
  for (int j = 0; j < n; ++j) {
    const auto& l = m.joints[static_cast<std::size_t>(j)].limits;
    lo[j] = l.position_min;
    hi[j] = l.position_max;
    mid[j] = 0.5 * (lo[j] + hi[j]);
  }
  std::vector<VectorJ> poses{mid};
  VectorJ zero = VectorJ::Zero(n).cwiseMax(lo).cwiseMin(hi);
  poses.push_back(zero);
  const int corners = n <= 6 ? 1 << n : 2;
  for (int k = 0; k < corners; ++k) {
    VectorJ q(n);
    for (int j = 0; j < n; ++j) q[j] = n <= 6 ? (((k >> j) & 1) ? hi[j] : lo[j]) : (k ? hi[j] : lo[j]);
    poses.push_back(q);
  }
  return poses;
}

// The smallest load a joint may see (kg·m², or kg on a prismatic joint): links the file leaves
// without mass would make the chain's mass matrix singular.
constexpr double kMinRevoluteLoad = 1e-3, kMinPrismaticLoad = 0.1;

void pad_massless_links(kin::Model& m, std::vector<std::string>& notes) {
  kin::Data data(m);
  const VectorJ q = VectorJ::Zero(m.nq);
  for (int j = m.nq - 1; j >= 0; --j) {
    auto& joint = m.joints[static_cast<std::size_t>(j)];
    const double have = kin::mass_matrix(m, data, q)(j, j);
    const bool rev = joint.type == kin::JointType::kRevolute;
    const double floor = rev ? kMinRevoluteLoad : kMinPrismaticLoad;
    if (have >= floor) continue;
    kin::LinkInertia& l = joint.link;
    if (rev) {
      l.inertia += Eigen::Matrix3d::Identity() * (floor - have);
    } else {
      l.mass += floor - have;
      l.inertia += Eigen::Matrix3d::Identity() * 1e-4;
    }
    char b[160];
    std::snprintf(b, sizeof b, "joint %s: almost no mass behind it in the file; the rig adds %.3g %s",
                  joint.name.c_str(), floor - have, rev ? "kg·m² about its axis" : "kg");
    notes.emplace_back(b);
  }
}

}  // namespace

PlantConfig derive_plant_config(kin::Model& model, const transmission::Transmission* t,
                                        std::vector<std::string>& notes) {
  const int n = model.nq;
  notes.emplace_back(
      "no drives: plants: in the file; the rig derives the arm from it: the chain's own dynamics, "
      "motors delivering the joints' effort and velocity limits through the " +
      std::string(t ? "transmission" : "joints directly (no transmission:)") +
      ", ideal current amplifiers, stiff elastic joints");
  pad_massless_links(model, notes);

  // What each motor must deliver (worst case over the range), and its nominal ratio.
  VectorJ torque(n), speed(n), ratio = VectorJ::Ones(n);
  std::optional<transmission::MotorRequirements> req;
  if (t) {
    req = transmission::motor_requirements(*t, model);
    if (!req) throw std::invalid_argument("the joint ranges leave the transmission's valid range");
  }
  const std::vector<VectorJ> poses = sample_poses(model);
  MatrixJ dphi_dq;
  if (t && transmission::motor_per_joint(*t, poses[0], dphi_dq) == transmission::Result::kOk)
    for (int j = 0; j < n; ++j)
      if (std::abs(dphi_dq(j, j)) > 1e-9) ratio[j] = dphi_dq(j, j);
  for (int j = 0; j < n; ++j) {
    const auto& l = model.joints[static_cast<std::size_t>(j)].limits;
    torque[j] = req ? req->torque[j] : l.effort;
    speed[j] = req ? req->velocity[j] : l.velocity;
  }
  // The load each joint sees, heaviest over the poses (the rotor is matched to it).
  kin::Data data(model);
  VectorJ load_max = VectorJ::Zero(n);
  for (const VectorJ& q : poses) {
    const MatrixJ& h = kin::mass_matrix(model, data, q);
    for (int j = 0; j < n; ++j) load_max[j] = std::max(load_max[j], h(j, j));
  }
  PlantConfig pc;
  for (int j = 0; j < n; ++j) {
    AxisPlantConfig a;
    a.joint = model.joints[static_cast<std::size_t>(j)].name;
    a.kind = PlantKind::kElectric;
    const double i = ratio[j];
    AxisDriveParams& e = a.electric;
    // A rotor matched to the heaviest load it sees through the ratio (inertia ratio 1).
    e.motor.rotor_inertia = std::max(load_max[j] / (i * i), 1e-7);
    // 10 A for the peak torque; torque and back-EMF constants equal (SI); 1 Ω; the bus 50 %
    // above what the top speed at full current needs.
    e.motor.current_limit = 10.0;
    e.motor.torque_constant = torque[j] / e.motor.current_limit;
    e.motor.back_emf_constant = e.motor.torque_constant;
    e.motor.resistance = 1.0;
    e.motor.inductance = 0.0;
    e.motor.viscous_friction = 0.0;
    e.motor.voltage_limit = 1.5 * (e.motor.back_emf_constant * speed[j] +
                                   e.motor.resistance * e.motor.current_limit);
    e.current_loop = {0.0, 0.0};  // with no inductance: the amplifier is an ideal current source
    // Elastic element: the two-mass mode at 800 rad/s at the heaviest pose, damping ratio 0.3.
    const double rotor_at_joint = e.motor.rotor_inertia * i * i;
    const double reduced = load_max[j] * rotor_at_joint / (load_max[j] + rotor_at_joint);
    const double w = 800.0;
    e.flexspline.stiffness = w * w * reduced;
    e.flexspline.damping = 2.0 * 0.3 * w * reduced;
    e.flexspline.ratio = i;
    pc.axes.push_back(a);
  }
  // The fastest mode of [q, θ_m] (rotors free or braked), bounded by the largest row sums of
  // the stiffness- and damping-over-inertia matrices: the links couple the joints through H⁻¹,
  // so a joint can see far less inertia than its diagonal (and its damping rate grows with it).
  double fastest_mode = 0;  // 1/s
  for (const VectorJ& q : poses) {
    const MatrixJ hinv = kin::mass_matrix(model, data, q).inverse();
    for (int j = 0; j < n; ++j) {
      const auto& e = pc.axes[static_cast<std::size_t>(j)].electric;
      double k_links = 0, c_links = 0;
      for (int k = 0; k < n; ++k) {
        const auto& f = pc.axes[static_cast<std::size_t>(k)].electric.flexspline;
        k_links += std::abs(hinv(j, k)) * f.stiffness;
        c_links += std::abs(hinv(j, k)) * f.damping;
      }
      const double rotor = e.motor.rotor_inertia * ratio[j] * ratio[j];
      const double k_rate = std::max(k_links, e.flexspline.stiffness / rotor);
      const double c_rate = std::max(c_links, e.flexspline.damping / rotor);
      fastest_mode = std::max({fastest_mode, std::sqrt(2.0 * k_rate), 2.0 * c_rate});
    }
  }
  // RK4 stays stable (and accurate) with |λh| <= 1 on the fastest mode.
  pc.substep = std::min(2.5e-4, 1.0 / fastest_mode);
  char b[128];
  std::snprintf(b, sizeof b, "plant step %.3g ms (fastest elastic mode %.0f rad/s)",
                pc.substep * 1e3, fastest_mode);
  notes.emplace_back(b);
  return pc;
}

}  // namespace jointd::rig
