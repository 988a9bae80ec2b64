# YG-1 — the 5-DOF all-revolute arc-welding arm of the book's example 2-4 (figs. 2-15..2-20),
# as its equivalent open chain. The example's link transforms (a), (b) are not in modified-DH
# form as printed; the table below is the same chain rewritten in modified DH (2-18): the tool
# pose equals T1·T2·T3·T4·T5·Te of the example for every q (frames 1, 2 and 4 are placed
# differently; frames 3 and 5 coincide with the book's).
#
# Sign of joint 2: positive in the direction of the lower-arm drive θ'2, opposite to θ2 in the
# book's T_2^1. With it the upper arm's absolute angle is θ2 + θ3 and the wrist's θ2 + θ3 + θ4,
# the combinations the drive relations of spec §2 assume (θ'3 = θ3 + θ2, θ'4 = θ4 + θ3 + θ2).
# q = (θ1, −θ2_book, θ3, θ4, θ5). At q = 0 the lower arm is vertical and the upper arm horizontal.
#
# Link lengths are illustrative (the book gives none): l1 = 0.60 (base to shoulder), l2 = 0.60
# (lower arm), l3 = 0.60 (upper arm), l4 = 0.10 (wrist bend to flange), l5 = 0.15 (torch), tool
# preset angle α = 30°. Masses and inertias are illustrative boxes/cylinders (not in the book).
# Joint speed and effort limits are what the 400 W / 200 W motors can deliver through the drive
# train below when all joints move at once (`jointctl transmission --robot yg1 --limits`).
# Workspace limits of the book's §5: −135° ≤ θ1 ≤ 135°, −40° ≤ θ2 ≤ 40°; the parallelogram
# limits the angle between the arms β = 90° + θ3 to [50°, 130°] and the upper arm's angle to the
# horizontal α = θ2 + θ3 to [−20°, 40°] (a coupled limit).
name: yg1
description: YG-1 5-DOF arc-welding robot (book example 2-4), equivalent open chain
gravity: [0, 0, -9.81]
joints:
  - name: waist
    alpha: 0 deg
    a: 0
    d: 0.60          # l1
    offset: 90 deg
    limits: {min: -135 deg, max: 135 deg, velocity: 90 deg, acceleration: 300 deg, jerk: 2000 deg, effort: 250}
    link: {mass: 25, com: [0, 0, -0.15], cylinder: {radius: 0.15, length: 0.3, axis: z}}
  - name: lower_arm
    alpha: 90 deg
    a: 0
    d: 0
    offset: 90 deg
    limits: {min: -40 deg, max: 40 deg, velocity: 20 deg, acceleration: 100 deg, jerk: 1000 deg, effort: 300}
    link: {mass: 12, com: [0.30, 0, 0], box: {x: 0.60, y: 0.10, z: 0.12}}
  - name: upper_arm
    alpha: 0 deg
    a: 0.60          # l2
    d: 0
    offset: -90 deg
    limits: {min: -40 deg, max: 40 deg, velocity: 25 deg, acceleration: 100 deg, jerk: 1000 deg, effort: 200}
    link: {mass: 8, com: [0.30, 0, 0], box: {x: 0.60, y: 0.08, z: 0.10}}
  - name: wrist_bend
    alpha: 0 deg
    a: 0.60          # l3
    d: 0
    offset: 90 deg
    limits: {min: -90 deg, max: 90 deg, velocity: 80 deg, acceleration: 300 deg, jerk: 3000 deg, effort: 30}
    link: {mass: 3, com: [0.05, 0, 0], box: {x: 0.10, y: 0.08, z: 0.08}}
  - name: tool_roll
    alpha: 90 deg
    a: 0
    d: 0.10          # l4
    limits: {min: -180 deg, max: 180 deg, velocity: 80 deg, acceleration: 300 deg, jerk: 3000 deg, effort: 10}
    link: {mass: 1.5, com: [0, 0, 0.06], cylinder: {radius: 0.03, length: 0.15, axis: z}}
# T_e^5 of the example: Trans(0, 0, l5)·RotY(α), α = 30° (torch preset angle).
tool: {xyz: [0, 0, 0.15], rpy: [0, 30 deg, 0]}
coupled_limits:
  - name: upper_arm_to_horizontal   # α = θ2 + θ3
    coefficients: [0, 1, 1, 0, 0]
    min: -20 deg
    max: 40 deg
  - name: angle_between_arms        # β − 90° = θ3 (β in [50°, 130°])
    coefficients: [0, 0, 1, 0, 0]
    min: -40 deg
    max: 40 deg

# Drive train (issue 3; kinematics/transmission, schema in config/transmission_loader.hpp).
# Book (fig. 2-15): waist by a 400 W DC motor + harmonic drive; lower and upper arm by 400 W
# motors turning ball screws (the upper one through the parallelogram's crank and pull rod);
# wrist bend and tool roll by 200 W motors at the base + harmonic drives, chains along both arms
# (equal sprockets) and a bevel differential in the wrist. Geometry, teeth, leads and encoders
# are chosen here (the book gives none): the screw triangles keep the included angle at the joint
# within [50°, 130°] (lower arm) and [60°, 120°] (upper arm) over the whole joint range, far from
# the dead centres at 0° and 180°. Drive angles (spec §2): θ'2 lower arm, θ'3 upper arm and θ'4
# wrist are absolute (parallelogram, chains); the coupling makes the joints relative.
transmission:
  motors:
    - name: S               # waist
      encoder: {type: incremental, counts_per_rev: 4000, direction: 1, home_position: 0}
      limits: {velocity: 314, torque: 3.8}       # 400 W DC servo, 3000 rpm, 3× rated 1.27 N·m
      element:
        type: reducer
        stages:
          - harmonic_drive: {flexspline_teeth: 200, circular_spline_teeth: 202}   # 1:100, reversing
        direction: -1       # motor mounted so that +φ turns the waist +
      stiffness: 4.0e4      # N·m/rad at the harmonic drive's output
    - name: L               # lower arm: ball screw 12 on lug 11 (fig. 2-19)
      encoder: {type: incremental, counts_per_rev: 4000, direction: 1, home_position: 0}
      limits: {velocity: 314, torque: 3.8}
      element:
        type: linkage
        actuator: ball_screw
        lead: 0.005         # m per revolution
        geometry: fig_2_19
        BC: 0.25            # joint B to lug C on the lower arm, m
        BD: 0.45            # joint B to the screw's base pivot D, m
        AB: 0.30
        AC: 0.06            # β2 = atan(AC/AB) = 11.31°
        Omega: 78.69 deg    # θ'2 = α2 + β2 + Ω2 − 180° = α2 − 90°
        s0: 0.515           # DC at φ = 0 (≈ the length at θ2 = 0)
        stroke: [0.33, 0.66]
      stiffness: 1.053e6    # N/m along the screw: 0.667 N·m/rad at the motor, the rig's spring
    - name: U               # upper arm: ball screw 14 on the parallelogram's crank (fig. 2-20)
      encoder: {type: incremental, counts_per_rev: 4000, direction: 1, home_position: 0}
      limits: {velocity: 314, torque: 3.8}
      element:
        type: linkage
        actuator: ball_screw
        lead: 0.005
        geometry: fig_2_20
        GF: 0.20
        HF: 0.40
        GE: 0.05
        FE: 0.25            # β3 = atan(GE/FE) = 11.31°
        offset: -91.31 deg  # θ'3 (upper arm to horizontal) = α3 + β3 + offset = α3 − 80°
        s0: 0.447
        stroke: [0.32, 0.55]
      stiffness: 1.209e6    # N/m along the screw (0.765 N·m/rad at the motor)
    - name: B               # wrist bend: harmonic drive 13, chains in both arms
      encoder: {type: incremental, counts_per_rev: 4000, direction: 1, home_position: 0}
      limits: {velocity: 314, torque: 1.9}       # 200 W DC servo
      element:
        type: reducer
        stages:
          - harmonic_drive: {flexspline_teeth: 160, circular_spline_teeth: 162}   # 1:80
          - chain: {driving_teeth: 18, driven_teeth: 18}    # lower arm
          - chain: {driving_teeth: 18, driven_teeth: 18}    # upper arm
        direction: -1
      stiffness: 5.0e3
    - name: T               # tool roll: harmonic drive 8, chains, bevel gears 21/22
      encoder: {type: incremental, counts_per_rev: 4000, direction: 1, home_position: 0}
      limits: {velocity: 314, torque: 1.9}
      element:
        type: reducer
        stages:
          - harmonic_drive: {flexspline_teeth: 160, circular_spline_teeth: 162}
          - chain: {driving_teeth: 18, driven_teeth: 18}
          - chain: {driving_teeth: 18, driven_teeth: 18}
        direction: -1
      stiffness: 5.0e3
  coupling:
    # θ2 = θ'2, θ3 = θ'3 − θ'2, θ4 = θ'4 − θ'3, θ5 = θ'5 + i·θ'4 (spec §2, corrected inverse).
    # Equal bevel gears (Z_b/Z_a = 1 in (5-2)): bending the wrist turns the flange the other way.
    - type: parallelogram_chain
      joints: [lower_arm, upper_arm, wrist_bend, tool_roll]
      differential_ratio: -1

# Rig plant parameters (issue 6; schema in config/plant_loader.hpp): 400 W DC servos on the
# waist, lower and upper arm, 200 W on the wrist (the transmission section's limits: 1.27 / 0.64
# N·m rated, 3000 r/min at 48 V). Electrical constants are assumed; the lower and upper arm's
# ratios are the ball-screw linkages' nominal ratios near the zero pose (≈ 2π/lead × lever; the
# configuration-dependent ratio of the transmission section is not yet applied by the rig).
drives:
  plants:
    substep: 2.5e-4
    axes:
      - joint: waist
        motor: {resistance: 0.6, inductance: 1.5e-3, torque_constant: 0.14, back_emf_constant: 0.14,
                rotor_inertia: 1.2e-4, viscous_friction: 2.0e-4, current_limit: 27, voltage_limit: 48}
        current_loop: {kp: 4.5, ki: 1800}
        flexspline: {stiffness: 4.0e4, damping: 10, ratio: 100}
        encoder: {counts_per_rev: 4000}
      - joint: lower_arm
        motor: {resistance: 0.6, inductance: 1.5e-3, torque_constant: 0.14, back_emf_constant: 0.14,
                rotor_inertia: 1.2e-4, viscous_friction: 2.0e-4, current_limit: 27, voltage_limit: 48}
        current_loop: {kp: 4.5, ki: 1800}
        flexspline: {stiffness: 6.0e4, damping: 10, ratio: 300}
        encoder: {counts_per_rev: 4000}
      - joint: upper_arm
        motor: {resistance: 0.6, inductance: 1.5e-3, torque_constant: 0.14, back_emf_constant: 0.14,
                rotor_inertia: 1.2e-4, viscous_friction: 2.0e-4, current_limit: 27, voltage_limit: 48}
        current_loop: {kp: 4.5, ki: 1800}
        flexspline: {stiffness: 6.0e4, damping: 10, ratio: 280}
        encoder: {counts_per_rev: 4000}
      - joint: wrist_bend
        motor: {resistance: 1.3, inductance: 2.0e-3, torque_constant: 0.11, back_emf_constant: 0.11,
                rotor_inertia: 6.0e-5, viscous_friction: 1.0e-4, current_limit: 17, voltage_limit: 48}
        current_loop: {kp: 6, ki: 3900}
        flexspline: {stiffness: 5.0e3, damping: 0.2, ratio: 80}
        encoder: {counts_per_rev: 4000}
      - joint: tool_roll
        motor: {resistance: 1.3, inductance: 2.0e-3, torque_constant: 0.11, back_emf_constant: 0.11,
                rotor_inertia: 6.0e-5, viscous_friction: 1.0e-4, current_limit: 17, voltage_limit: 48}
        current_loop: {kp: 6, ki: 3900}
        flexspline: {stiffness: 5.0e3, damping: 0.2, ratio: 80}
        encoder: {counts_per_rev: 4000}

# The servo amplifiers on the CAN bus (config/canopen_loader.hpp; docs/can-drivers.md): one CiA 402
# drive per joint, node id = joint number, cyclic synchronous position at 250 Hz. jointsim serves
# them (with the plants of `drives: plants:` above); `jointd --check-config` budgets the bus.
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
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: lower_arm
          node: 2
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: upper_arm
          node: 3
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: wrist_bend
          node: 4
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: tool_roll
          node: 5
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position, torque_offset]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
