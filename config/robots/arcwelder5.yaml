# The 5-DOF arc-welding arm of the book's ch. 4 §5.7 (waist vibration example), table 4-2.
# Same joint structure and sign conventions as yg1.yaml (waist, lower arm, upper arm, wrist bend,
# tool roll; q = 0: lower arm vertical, upper arm horizontal), except that at q = 0 the arm
# points along +x (the book's fig. 4-29 frame) where YG-1's points along +y (waist offset 0).
#
# From the book (table 4-2, fig. 4-28): masses 228 (waist housing), 35 (lower arm), 38 (upper
# arm), 5.15 (wrist + end link, "4,5") kg; lengths l2 = 0.6, l3 = 0.8, l45 = 0.25 m; COM
# distances l2c = 0.265 (from the shoulder), l3c = 0.39 (from the elbow), l45c = 0.867 (from the
# elbow, i.e. 0.067 beyond the wrist); I_x and I_z about the COM, parallel to x0 (forward) and z0
# (vertical) in the zero pose: link 1 I_z = 7.719; lower arm 1.215 / 0.377; upper arm 0.202 /
# 4.77; wrist 1.86e-3 / 2.1e-3 kg·m².
# Assumed here (the book is silent): the shoulder lies at the base origin (the test path's
# z0 = 0.6 is measured from it, so the path centre (1.05, 0, 0.6) is the zero-pose tool point);
# I_y of each link equals its other transverse moment (lower arm I_y = I_x, upper arm and wrist
# I_y = I_z); link 1's I_x = I_y = I_z (they never act: link 1 only turns about z); the wrist's
# mass sits on link 4 and the tool-roll link carries only an assumed 1e-3 kg·m² about its axis; the waist housing's COM is on the axis.
# The parallelogram's crank (6) and pull rod (7) are not bodies of the open chain; the waist
# example's I_R (4-2 (f)) adds them explicitly.
# Limits: θ1 in [−135°, 135°] and θ3 in [−40°, 40°] from the book's (i)..(k). Its θ2 range
# [−40°, 20°] does not cover its own test path with these lengths in either sign (the path's
# near end needs ≈ 30° of back lean, its far end more than 20° forward), so the lower arm gets
# YG-1's ±40°;
# wrist limits, speeds and efforts are assumed.
name: arcwelder5
description: 5-DOF arc-welding arm of ch. 4 §5.7 (table 4-2)
gravity: [0, 0, -9.81]
joints:
  - name: waist
    alpha: 0 deg
    a: 0
    d: 0
    limits: {min: -135 deg, max: 135 deg, velocity: 90 deg, acceleration: 200 deg, jerk: 2000 deg, effort: 2000}
    link: {mass: 228, inertia: [7.719, 7.719, 7.719]}
  - name: lower_arm
    alpha: 90 deg
    a: 0
    d: 0
    offset: 90 deg
    limits: {min: -40 deg, max: 40 deg, velocity: 60 deg, acceleration: 200 deg, jerk: 2000 deg, effort: 3000}
    # frame 2's x axis runs along the lower arm; I about the arm axis = I_z of the table (0.377)
    link: {mass: 35, com: [0.265, 0, 0], inertia: [0.377, 1.215, 1.215]}
  - name: upper_arm
    alpha: 0 deg
    a: 0.6
    d: 0
    offset: -90 deg
    limits: {min: -40 deg, max: 40 deg, velocity: 60 deg, acceleration: 200 deg, jerk: 2000 deg, effort: 1500}
    # frame 3's x axis runs along the upper arm; I about the arm axis = I_x of the table (0.202)
    link: {mass: 38, com: [0.39, 0, 0], inertia: [0.202, 4.77, 4.77]}
  - name: wrist_bend
    alpha: 0 deg
    a: 0.8
    d: 0
    offset: 90 deg
    limits: {min: -90 deg, max: 90 deg, velocity: 180 deg, acceleration: 600 deg, jerk: 6000 deg, effort: 80}
    # frame 4 is turned 90° about z against the upper arm: its y axis points back along the arm
    link: {mass: 5.15, com: [0, -0.067, 0], inertia: [2.1e-3, 1.86e-3, 2.1e-3]}
  - name: tool_roll
    alpha: 90 deg
    a: 0
    d: 0.25
    limits: {min: -180 deg, max: 180 deg, velocity: 360 deg, acceleration: 1200 deg, jerk: 10000 deg, effort: 20}
    # assumed: the flange and torch holder's inertia about the roll axis (the book lumps their
    # mass into link "4,5"); without it the roll joint would have no inertia at all
    link: {mass: 0, inertia: [0, 0, 1.0e-3]}
tool:
  xyz: [0, 0, 0]
  rpy: [0, 0, 0]
  # Cartesian moves (docs/cartesian.md); the book's seam runs at 0.3 m/s. A command may ask less.
  limits: {speed: 0.5, acceleration: 2, jerk: 20, angular_speed: 1.5, angular_acceleration: 6,
           angular_jerk: 60}

# Drive train (issue 3; schema in config/transmission_loader.hpp). Waist: DC motor + harmonic
# drive, i = 100 (ch. 4 §5.7: "i = 100"). The other reducers are not given in the book; the
# ratios below are assumed harmonic drives of the usual sizes (1:120 arms, 1:80 wrist).
transmission:
  motors:
    - name: waist
      encoder: {type: absolute, counts_per_rev: 8192}
      element:
        type: reducer
        stages:
          - harmonic_drive: {flexspline_teeth: 200, circular_spline_teeth: 202}   # i = 100
        direction: -1
      stiffness: 1.27e6     # K_H, N·m/rad at the output (ch. 4 §5.7)
    - encoder: {type: absolute, counts_per_rev: 8192}
      element: {type: reducer, ratio: 120}
      stiffness: 5.0e5
    - encoder: {type: absolute, counts_per_rev: 8192}
      element: {type: reducer, ratio: 120}
      stiffness: 3.0e5
    - encoder: {type: absolute, counts_per_rev: 8192}
      element: {type: reducer, ratio: 80}
      stiffness: 2.0e4
    - encoder: {type: absolute, counts_per_rev: 8192}
      element: {type: reducer, ratio: 80}
      stiffness: 2.0e4

# Rig plant parameters (issue 6; schema in config/plant_loader.hpp). Waist from ch. 4 §5.7:
# I_m = 5.56e-3 kg·m² (rotor + wave generator), K_a = 0.672 N·m/A, K_b = 69.1 mV/(r/min)
# = 0.660 V·s/rad, R_a = 5.06 Ω, K_H = 1.27e6 N·m/rad, C_H = 76.2 N·m·s/rad, i = 100. The book's
# K_m = 50 and C_m = 0.142 do not follow from its K_p = 230 V/rad and f (K_p K_a/R_a = 30.5,
# K_a K_b/R_a = 0.088): the position loop gain below is chosen so that K_m = K_p K_a/R_a = 50
# (K_p = 376.5 V/rad) and the viscous friction so that C_m = f + K_a K_b/R_a = 0.142 (f = 0.054).
# L_a, the limits and every other joint's drive are assumed.
drives:
  plants:
    substep: 2.5e-4
    axes:
      - joint: waist
        motor: {resistance: 5.06, inductance: 5.0e-3, torque_constant: 0.672,
                back_emf_constant: 0.660, rotor_inertia: 5.56e-3, viscous_friction: 0.054,
                current_limit: 20, voltage_limit: 150}
        current_loop: {kp: 15, ki: 15000}
        position_loop: {kp: 376.5}
        flexspline: {stiffness: 1.27e6, damping: 76.2, ratio: 100}
        encoder: {counts_per_rev: 8192}
      - joint: lower_arm
        motor: {resistance: 1.0, inductance: 3.0e-3, torque_constant: 0.5, back_emf_constant: 0.5,
                rotor_inertia: 1.0e-3, viscous_friction: 1.0e-3, current_limit: 20, voltage_limit: 150}
        current_loop: {kp: 9, ki: 3000}
        flexspline: {stiffness: 5.0e5, damping: 20, ratio: 120}
        encoder: {counts_per_rev: 8192}
      - joint: upper_arm
        motor: {resistance: 1.0, inductance: 3.0e-3, torque_constant: 0.5, back_emf_constant: 0.5,
                rotor_inertia: 1.0e-3, viscous_friction: 1.0e-3, current_limit: 20, voltage_limit: 150}
        current_loop: {kp: 9, ki: 3000}
        flexspline: {stiffness: 3.0e5, damping: 10, ratio: 120}
        encoder: {counts_per_rev: 8192}
      - joint: wrist_bend
        motor: {resistance: 3.0, inductance: 2.0e-3, torque_constant: 0.1, back_emf_constant: 0.1,
                rotor_inertia: 5.0e-5, viscous_friction: 5.0e-5, current_limit: 6, voltage_limit: 60}
        current_loop: {kp: 6, ki: 9000}
        flexspline: {stiffness: 2.0e4, damping: 0.5, ratio: 80}
        encoder: {counts_per_rev: 8192}
      - joint: tool_roll
        motor: {resistance: 3.0, inductance: 2.0e-3, torque_constant: 0.1, back_emf_constant: 0.1,
                rotor_inertia: 5.0e-5, viscous_friction: 5.0e-5, current_limit: 6, voltage_limit: 60}
        current_loop: {kp: 6, ki: 9000}
        flexspline: {stiffness: 2.0e4, damping: 0.5, ratio: 80}
        encoder: {counts_per_rev: 8192}

# The servo amplifiers on the CAN bus (config/canopen_loader.hpp; docs/can-drivers.md): one CiA 402
# drive per joint, node id = joint number, cyclic synchronous position at 250 Hz. jointsim serves
# them (with the plants of `drives: plants:` above); `jointd --check-config` budgets the bus.
# Position unit: 2^17 counts per motor revolution (a 17-bit drive's own unit). With 4096 the
# 250 Hz target staircase (1.5e-5 rad at the waist) kept the lightly damped wrist modes ringing
# at constant speed, and that ringing hid the book's profile comparison (docs/cartesian.md).
canopen:
  cycle_rate: 250
  buses:
    - name: can0
      uri: udp://127.0.0.1:15001?local=15000
      master_heartbeat: 0.01
      drives:
        - name: waist
          node: 1
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 131072, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: lower_arm
          node: 2
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 131072, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: upper_arm
          node: 3
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 131072, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: wrist_bend
          node: 4
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 131072, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: tool_roll
          node: 5
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 131072, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
