# A heavy-duty two-axis hydraulic handling arm (rig example for the electro-hydraulic servo of
# ch. 4 §5.2, fig. 4-20): a vertical lift and a horizontal reach, each a double-acting cylinder
# driving its prismatic joint directly (θ_m = y, (4-35)). q = 0 is mid-stroke for both.
# All numbers are assumed (the book gives the model, not a machine): 14 MPa supply, 63/45 mm
# bores, 60 l/min and 40 l/min servo valves.
name: hydraulic2
description: two-axis hydraulic lift-and-reach arm (rig example, assumed data)
gravity: [0, 0, -9.81]
joints:
  - name: lift                  # along z0: d1 = 1.0 + q1
    type: prismatic
    alpha: 0 deg
    a: 0
    d: 1.0
    theta: 90 deg               # x1 along y0, so that RotX(90°) below turns z2 onto x0
    limits: {min: -0.25, max: 0.25, velocity: 0.4, acceleration: 2, jerk: 20, effort: 40000}
    link: {mass: 300, com: [0, 0, 0], inertia: [20, 20, 20]}
  - name: reach                 # along x0: d2 = 0.8 + q2
    type: prismatic
    alpha: 90 deg
    a: 0
    d: 0.8
    limits: {min: -0.3, max: 0.3, velocity: 0.5, acceleration: 3, jerk: 30, effort: 20000}
    link: {mass: 150, com: [0, 0, -0.3], inertia: [8, 8, 1]}
tool: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}

# Rig plant parameters (issue 6; schema in config/plant_loader.hpp).
drives:
  plants:
    substep: 1.0e-4             # RK4 limit: the laminar orifice region at a stop (λ ≈ 1.7e4/s)
    axes:
      - joint: lift
        hydraulic:
          supply_pressure: 14.0e6
          valve_coefficient: 3.78e-4    # 60 l/min at 1 mm spool and P_s/2 across each edge
          spool_max: 1.0e-3
          spool_time_constant: 2.0e-3   # valve bandwidth ≈ 80 Hz
          bulk_modulus: 1.4e9
          piston_area: 3.1e-3           # 63 mm bore, double rod
          stroke: 0.5
          dead_volume: 1.0e-4
          leakage: 1.0e-12
          mass: 470                     # m + m_p: piston and rod 20 kg + both links
          viscous_friction: 3000
          coulomb_friction: 400
          friction_velocity: 1.0e-3
        encoder: {counts_per_metre: 100000}   # linear scale on the piston
      - joint: reach
        hydraulic:
          supply_pressure: 14.0e6
          valve_coefficient: 2.52e-4    # 40 l/min
          spool_max: 1.0e-3
          spool_time_constant: 2.0e-3
          bulk_modulus: 1.4e9
          piston_area: 1.6e-3           # 45 mm bore
          stroke: 0.6
          dead_volume: 8.0e-5
          leakage: 1.0e-12
          mass: 165
          viscous_friction: 1500
          coulomb_friction: 200
          friction_velocity: 1.0e-3
        encoder: {counts_per_metre: 100000}

# The valves on the CAN bus (config/canopen_loader.hpp; docs/hydraulics.md): one CiA 408 servo
# valve per cylinder, node id = joint number, in spool position closed loop (the valve's own fast
# spool loop; jointd closes the position loop on the piston transducer the valve reads, 0x6601:1,
# 10 µm counts as the plants' linear scales). The two valves use different spool scales (16384 and
# 10000 = 100 %), as makers do: the file says, nothing is assumed. jointsim serves them with the
# hydraulic arm of `drives: plants:` above; `jointd --check-config` budgets the bus.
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
            transducer: {counts_per_metre: 100000}
          rpdo:
            - {number: 1, transmission_type: 1, map: [device_control_word, spool_set_point]}
          tpdo:
            - {number: 1, transmission_type: 1,
               map: [device_status_word, spool_actual, axis_position_actual]}

# jointd's position loop per valve (docs/hydraulics.md): P on the piston transducer to the spool
# (per unit of its stroke), FF1 the valve's flow gain inverted (spool per m/s of piston speed at
# half the supply pressure across each edge: area / flow at full spool).
controller:
  pid:
    lift: {Pgain: 15, FF1: 3.1}
    reach: {Pgain: 17, FF1: 2.4}
