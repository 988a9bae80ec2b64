# A mixed arm: hydraulic2's lift and reach cylinders (CiA 408 valves) with an electric wrist roll
# (a CiA 402 servo) at the end of the reach — one file, one bus. The reach's piston position comes
# from a separate linear encoder (a CiA 406 node) rather than the valve's own transducer input,
# to show both ways the robot file can say it. All numbers are assumed, as for hydraulic2.
name: mixed3
description: hydraulic lift and reach with an electric wrist roll (rig example, assumed data)
gravity: [0, 0, -9.81]
joints:
  - name: lift                  # along z0: d1 = 1.0 + q1
    type: prismatic
    alpha: 0 deg
    a: 0
    d: 1.0
    theta: 90 deg
    limits: {min: -0.25, max: 0.25, velocity: 0.4, acceleration: 2, jerk: 20, effort: 40000}
    link: {mass: 300, com: [0, 0, 0], inertia: [20, 20, 20]}
  - name: reach                 # along x0: d2 = 0.8 + q2
    type: prismatic
    alpha: 90 deg
    a: 0
    d: 0.8
    limits: {min: -0.3, max: 0.3, velocity: 0.5, acceleration: 3, jerk: 30, effort: 20000}
    link: {mass: 150, com: [0, 0, -0.3], inertia: [8, 8, 1]}
  - name: wrist                 # roll about the reach's axis
    type: revolute
    alpha: 0 deg
    a: 0
    d: 0.1
    limits: {min: -3.0, max: 3.0, velocity: 3, acceleration: 20, jerk: 200, effort: 60}
    link: {mass: 8, com: [0, 0, 0.05], inertia: [0.05, 0.05, 0.04]}
tool: {xyz: [0, 0, 0.15], rpy: [0, 0, 0]}

# The valves, the wrist's servo and the reach's linear encoder on the CAN bus
# (config/canopen_loader.hpp; docs/hydraulics.md). jointsim serves them with the plants of
# drives: plants: drives: below: each cylinder on its own (valve, chambers, leakage, end stops,
# moving mass, friction), the wrist's DC motor on its own.
canopen:
  cycle_rate: 500
  buses:
    - name: can0
      uri: udp://127.0.0.1:15001?local=15000
      master_heartbeat: 0.01
      drives:
        - name: lift
          node: 1
          device_type: 0x00010198
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          valve:
            control_mode: spool_closed_loop
            spool_full_scale: 16384
            transducer: {counts_per_metre: 100000}
          rpdo:
            - {number: 1, transmission_type: 1, map: [device_control_word, spool_set_point]}
          tpdo:
            - {number: 1, transmission_type: 1,
               map: [device_status_word, spool_actual, axis_position_actual]}
        - name: reach
          node: 2
          device_type: 0x00010198
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          valve:
            control_mode: spool_closed_loop
            spool_full_scale: 10000
            transducer: {counts_per_metre: 200000, zero: 1000000, node: 12}
          rpdo:
            - {number: 1, transmission_type: 1, map: [device_control_word, spool_set_point]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [device_status_word, spool_actual]}
        - name: wrist
          node: 3
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: reach_scale           # the reach's linear encoder, 5 µm counts
          node: 12
          device_type: 0x00010196
          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}
          tpdo:
            - {number: 1, transmission_type: 1, map: [position_value]}

# The rig's plants (rig/plants/plant_loader.hpp): no coupled arm (no axes:), each drive on its
# own plant — hydraulic2's cylinders; a 200 W servo on the wrist turning it directly (its inertia
# with the wrist's own).
drives:
  plants:
    step: 1.0e-4
    drives:
      - name: lift
        hydraulic: {supply_pressure: 14.0e6, valve_coefficient: 3.78e-4, spool_max: 1.0e-3,
                    spool_time_constant: 2.0e-3, bulk_modulus: 1.4e9, piston_area: 3.1e-3,
                    stroke: 0.5, dead_volume: 1.0e-4, leakage: 1.0e-12, mass: 480,
                    viscous_friction: 3000, coulomb_friction: 400, friction_velocity: 1.0e-3}
      - name: reach
        hydraulic: {supply_pressure: 14.0e6, valve_coefficient: 2.52e-4, spool_max: 1.0e-3,
                    spool_time_constant: 2.0e-3, bulk_modulus: 1.4e9, piston_area: 1.6e-3,
                    stroke: 0.6, dead_volume: 8.0e-5, leakage: 1.0e-12, mass: 175,
                    viscous_friction: 1500, coulomb_friction: 200, friction_velocity: 1.0e-3}
      - name: wrist
        motor: {resistance: 1.3, inductance: 0, torque_constant: 0.11, back_emf_constant: 0.11,
                rotor_inertia: 0.05, viscous_friction: 1.0e-3, current_limit: 17,
                voltage_limit: 48}
        max_torque: 1.8
        loops: {position_p: 30, velocity_p: 5, velocity_i: 50}

# jointd's position loops: the valves' as hydraulic2's (P on the piston to the spool, FF1 the
# valve's inverted flow gain); the wrist's drive closes its own (csp).
controller:
  pid:
    lift: {Pgain: 15, FF1: 3.1}
    reach: {Pgain: 17, FF1: 2.4}
