# PUMA 560 at 1 kHz (issue 16): the same arm as puma560.yaml — chain, limits, transmission,
# rig plants — with its six drives split over two CAN buses so a 1 kHz cycle fits each bus's
# budget (--check-config: each bus under the 80 % load ceiling). Keep the two files' arm alike.
#
# PUMA 560 — the book's table 2-2 (modified DH, Craig's frames), examples 2-2 and 2-3.
# Inertial parameters: link i is the body moved by joint i; COM and inertia about the COM are in
# frame i; all products of inertia are zero (Armstrong, Khatib & Burdick 1986 values as
# tabulated for these frames). Position limits: the published PUMA 560 joint ranges (Craig,
# fig. 3.21). Velocity/acceleration/jerk limits are conservative operating values chosen here
# (the manufacturer publishes none per joint); efforts are the commonly cited maximum joint torques.
name: puma560_1khz
description: Unimation PUMA 560, 6-DOF, all revolute; 1 kHz on two CAN buses
gravity: [0, 0, -9.81]
joints:
  - name: j1
    alpha: 0 deg
    a: 0
    d: 0
    limits: {min: -160 deg, max: 160 deg, velocity: 2.5, acceleration: 5, jerk: 50, effort: 97.6}
    link: {mass: 0, inertia: [0, 0, 0.35]}
  - name: j2
    alpha: -90 deg
    a: 0
    d: 0
    limits: {min: -225 deg, max: 45 deg, velocity: 2.5, acceleration: 5, jerk: 50, effort: 186.4}
    link: {mass: 17.4, com: [0.068, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539]}
  - name: j3
    alpha: 0 deg
    a: 0.4318
    d: 0.15005
    limits: {min: -45 deg, max: 225 deg, velocity: 2.5, acceleration: 5, jerk: 50, effort: 89.4}
    # As published; its principal moments violate the triangle inequality, which the loader
    # refuses unless told why.
    link: {mass: 4.8, com: [0, 0.07, 0.0141], inertia: [0.066, 0.0125, 0.086],
           nonphysical_inertia_ok: "published PUMA 560 value (0.066 + 0.0125 < 0.086), kept for comparison with the literature"}
  - name: j4
    alpha: -90 deg
    a: 0.0203
    d: 0.4318
    limits: {min: -110 deg, max: 170 deg, velocity: 4, acceleration: 10, jerk: 100, effort: 24.2}
    link: {mass: 0.82, com: [0, 0, 0.019], inertia: [0.0018, 0.0018, 0.0013]}
  - name: j5
    alpha: 90 deg
    a: 0
    d: 0
    limits: {min: -100 deg, max: 100 deg, velocity: 4, acceleration: 10, jerk: 100, effort: 20.1}
    link: {mass: 0.34, com: [0, 0, 0], inertia: [0.0003, 0.0003, 0.0004]}
  - name: j6
    alpha: -90 deg
    a: 0
    d: 0
    limits: {min: -266 deg, max: 266 deg, velocity: 4, acceleration: 10, jerk: 100, effort: 21.3}
    link: {mass: 0.09, com: [0, 0, 0.032], inertia: [0.00015, 0.00015, 0.00004]}
# Tool frame = frame 6.
tool:
  xyz: [0, 0, 0]
  rpy: [0, 0, 0]
  # Cartesian moves (docs/cartesian.md): the tool point's speed (0.5 m/s, Unimate's rating),
  # acceleration, jerk, and its turning rate. A command may ask less, not more.
  limits: {speed: 0.5, acceleration: 2, jerk: 20, angular_speed: 1.5, angular_acceleration: 6,
           angular_jerk: 60}

# Drive train (issue 3; schema in config/transmission_loader.hpp): the published PUMA 560 gear
# ratios G = motor angle / joint angle (Armstrong, Khatib & Burdick 1986, as tabulated by Corke &
# Armstrong-Hélouvry, "A search for consensus among model parameters reported for the PUMA 560
# robot", 1994): −62.6111, 107.815, −53.7063, 76.0364, 71.923, 76.686. The wrist's mechanical
# coupling between joints 4–6 is not included: no value we could cite. Encoders: incremental,
# 250 lines (1000 counts after quadrature), homed at the index next to the potentiometer zero.
transmission:
  motors:
    - encoder: {type: incremental, counts_per_rev: 1000, home_position: 0}
      element: {type: reducer, ratio: -62.6111}
      stiffness: 3.0e4   # N·m/rad at the reducer's output (the rig's springs below)
    - encoder: {type: incremental, counts_per_rev: 1000, home_position: 0}
      element: {type: reducer, ratio: 107.815}
      stiffness: 3.0e4
    - encoder: {type: incremental, counts_per_rev: 1000, home_position: 0}
      element: {type: reducer, ratio: -53.7063}
      stiffness: 2.0e4
    - encoder: {type: incremental, counts_per_rev: 1000, home_position: 0}
      element: {type: reducer, ratio: 76.0364}
      stiffness: 3.0e3
    - encoder: {type: incremental, counts_per_rev: 1000, home_position: 0}
      element: {type: reducer, ratio: 71.923}
      stiffness: 3.0e3
    - encoder: {type: incremental, counts_per_rev: 1000, home_position: 0}
      element: {type: reducer, ratio: 76.686}
      stiffness: 2.0e3

# Rig plant parameters (issue 6; schema in config/plant_loader.hpp): DC motors with armature
# dynamics and amplifier current loops, each joint's reducer as a flexspline-like spring. Motor
# constants of the order of the PUMA's (Armstrong, Khatib & Burdick 1986: rotor inertia 200e-6 /
# 33e-6 kg·m², torque constant ≈ 0.26 / 0.09 N·m/A); resistance, inductance, the current loop
# (bandwidth 3000 rad/s: kp = L·ω, ki = R·ω) and the joint stiffnesses and dampings are assumed,
# the wrist's kept inside the RK4 limit at the 0.25 ms substep (tests/rig/plants/stability_test.cpp).
drives:
  plants:
    substep: 2.5e-4
    axes:
      - joint: j1
        motor: {resistance: 1.6, inductance: 4.5e-3, torque_constant: 0.26, back_emf_constant: 0.26,
                rotor_inertia: 2.0e-4, viscous_friction: 1.5e-3, current_limit: 12, voltage_limit: 60}
        current_loop: {kp: 13.5, ki: 4800}
        flexspline: {stiffness: 3.0e4, damping: 20, ratio: -62.6111}
        encoder: {counts_per_rev: 1000}
      - joint: j2
        motor: {resistance: 1.6, inductance: 4.5e-3, torque_constant: 0.26, back_emf_constant: 0.26,
                rotor_inertia: 2.0e-4, viscous_friction: 1.5e-3, current_limit: 12, voltage_limit: 60}
        current_loop: {kp: 13.5, ki: 4800}
        flexspline: {stiffness: 3.0e4, damping: 20, ratio: 107.815}
        encoder: {counts_per_rev: 1000}
      - joint: j3
        motor: {resistance: 1.6, inductance: 4.5e-3, torque_constant: 0.26, back_emf_constant: 0.26,
                rotor_inertia: 2.0e-4, viscous_friction: 1.5e-3, current_limit: 12, voltage_limit: 60}
        current_loop: {kp: 13.5, ki: 4800}
        flexspline: {stiffness: 2.0e4, damping: 5, ratio: -53.7063}
        encoder: {counts_per_rev: 1000}
      - joint: j4
        motor: {resistance: 3.9, inductance: 3.0e-3, torque_constant: 0.09, back_emf_constant: 0.09,
                rotor_inertia: 3.3e-5, viscous_friction: 4.0e-5, current_limit: 5, voltage_limit: 60}
        current_loop: {kp: 9.0, ki: 11700}
        flexspline: {stiffness: 3.0e3, damping: 0.1, ratio: 76.0364}
        encoder: {counts_per_rev: 1000}
      - joint: j5
        motor: {resistance: 3.9, inductance: 3.0e-3, torque_constant: 0.09, back_emf_constant: 0.09,
                rotor_inertia: 3.3e-5, viscous_friction: 4.0e-5, current_limit: 5, voltage_limit: 60}
        current_loop: {kp: 9.0, ki: 11700}
        flexspline: {stiffness: 3.0e3, damping: 0.05, ratio: 71.923}
        encoder: {counts_per_rev: 1000}
      - joint: j6
        motor: {resistance: 3.9, inductance: 3.0e-3, torque_constant: 0.09, back_emf_constant: 0.09,
                rotor_inertia: 3.3e-5, viscous_friction: 4.0e-5, current_limit: 5, voltage_limit: 60}
        current_loop: {kp: 9.0, ki: 11700}
        flexspline: {stiffness: 2.0e3, damping: 0.01, ratio: 76.686}
        encoder: {counts_per_rev: 1000}

# The servo amplifiers: one CiA 402 drive per joint, cyclic synchronous position at 1 kHz, the
# base axes (j1-j3) on can0 and the wrist (j4-j6) on can1, each bus with its own SYNC. jointsim
# serves both (`jointsim --config puma560_1khz`); `jointd --check-config` budgets each bus.
# Six-byte PDOs (no torque_offset / torque_actual: puma560.yaml's eight-byte maps put each bus
# at 89 % of 1 Mbit/s at 1 kHz, over the 80 % ceiling; these give 77 %).
canopen:
  cycle_rate: 1000
  buses:
    - name: can0
      uri: udp://127.0.0.1:15001?local=15000
      master_heartbeat: 0.01
      drives:
        - name: j1
          node: 1
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual]}
        - name: j2
          node: 2
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual]}
        - name: j3
          node: 3
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual]}
    - name: can1
      uri: udp://127.0.0.1:15003?local=15002
      master_heartbeat: 0.01
      drives:
        - name: j4
          node: 4
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual]}
        - name: j5
          node: 5
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual]}
        - name: j6
          node: 6
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual]}
