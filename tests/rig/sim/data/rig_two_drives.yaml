# Two CSP drives and a hydraulic CSV axis for the jointsim tests (the bus is overridden by --bus).
canopen:
  cycle_rate: 500
  buses:
    - name: can0
      uri: loopback://jointsim-test
      master_heartbeat: 0.01
      drives:
        - name: joint1
          node: 1
          device_type: 0x00020192
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.05, master_timeout: 0.1}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
        - name: joint2
          node: 2
          mode: csp
          heartbeat: {producer: 0.01, timeout: 0.05, master_timeout: 0.1}
          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, rated_torque: 1.0}
          rpdo:
            - {number: 1, transmission_type: 1, map: [controlword, target_position]}
          tpdo:
            - {number: 1, transmission_type: 1, map: [statusword, position_actual, torque_actual]}
drives:
  plants:
    step: 0.0005
    drives:
      - name: joint1
        motor: {resistance: 1.0, inductance: 0.001, torque_constant: 0.1, back_emf_constant: 0.1,
                rotor_inertia: 1e-4, current_limit: 30, voltage_limit: 48}
        current_loop: {kp: 1, ki: 1000}
