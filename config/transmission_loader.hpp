// Reads the robot YAML's `transmission:` section into a transmission::Transmission and checks
// it against the model's joint ranges (dead centres, strokes, singular couplings, zero ratios).
// Problems go to section.diagnostics(), each naming the element and the offending value.
//
// transmission:
//   motors:                      # one per joint, in joint order; motor j drives drive angle a_j
//     - name: S                  # optional
//       encoder: {type: absolute, counts_per_rev: 8192, direction: 1, zero_offset: 0}
//                # or {type: incremental, counts_per_rev: 4000, direction: -1, home_position: 0.3}
//       limits: {velocity: 314, acceleration: 3.0e4, torque: 1.27}        # optional, each
//       stiffness: 3.0e4         # optional: a reducer's at its output, N·m/rad (a harmonic drive's
//                                # catalogue K); a linkage's along the actuator, N/m (compliance.hpp)
//       element:
//         type: reducer          # a = direction · Π(stage speed ratios) · φ + offset
//         ratio: 100             # reduction ω_in/ω_out (signed), or a list of stages:
//         stages:                # harmonic_drive {flexspline_teeth, circular_spline_teeth},
//           - ratio: 100         # rv {z1, z2, z3, z4}, gear_pair {driving_teeth, driven_teeth,
//                                # internal}, chain / belt {driving_teeth, driven_teeth}
//         direction: 1           # optional mounting sense
//         offset: 0 deg          # optional: drive angle at φ = 0
//       element:
//         type: linkage          # figs. 2-19 / 2-20 (linear_actuator_linkage.hpp)
//         actuator: ball_screw   # φ motor angle, lead per screw revolution; or
//         lead: 0.01             # hydraulic_cylinder: φ is the piston position in metres
//         motor_revs_per_screw_rev: 1    # optional
//         geometry: fig_2_19     # BC, BD, AB, AC, Omega;  fig_2_20: GF, HF, GE, FE, offset
//         s0: 0.515              # actuator length at φ = 0 (m)
//         stroke: [0.33, 0.66]   # actuator length limits (m)
//   coupling:                    # optional list of blocks; joints outside every block: q_j = a_j
//     - type: parallelogram_chain   # joints [lower, upper, bend, roll], differential_ratio
//       joints: [2, 3, 4, 5]        # 1-based joint numbers or joint names
//       differential_ratio: -1
//     # bevel_differential {za, zb}; offset_wrist {z: [Z1..Z6]}; concurrent_wrist {z: [Z1..Z10]};
//     # double_offset_wrist {z: [Z1..Z4]}; scara_wrist; matrix {rows: [[...], ...]}
//   q0: [0, 0, 0, 0, 0]          # optional joint offsets (angles)
#pragma once

#include <optional>
#include <string>

#include "config/yaml_node.hpp"
#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"

namespace jointd::config {

// Smallest included angle a linkage may reach over the joint range (away from its dead centres).
inline constexpr double kLinkageDeadCentreMargin = 2.0 * 3.14159265358979323846 / 180.0;

std::optional<transmission::Transmission> read_transmission(const YamlNode& section,
                                                            const kin::Model& model);

// Reads `transmission:` from a robot YAML file; nullopt if the file has no such section.
// Throws ConfigError listing every problem.
std::optional<transmission::Transmission> load_transmission(const std::string& file,
                                                            const kin::Model& model);

}  // namespace jointd::config
