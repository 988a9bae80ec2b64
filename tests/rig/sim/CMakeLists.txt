jointd_test(test_rig_sim fault_test.cpp rig_test.cpp LIBS jointd_rig_sim)
# jointsim in another process over udp://127.0.0.1 (needs the jointsim program built first).
jointd_test(test_rig_jointsim jointsim_process_test.cpp LIBS jointd_rig_sim jointd_robot_config
  jointd_canopen_config)
add_dependencies(test_rig_jointsim jointsim)
jointd_test(test_rig_config rig_loader_test.cpp LIBS jointd_configured_rig)
jointd_test(test_rig_configured configured_rig_test.cpp LIBS jointd_configured_rig)
# Nodes described by an EDS (rig: drives: - eds:), booted by the master's BootSequence.
jointd_test(test_rig_eds_node eds_node_test.cpp LIBS jointd_configured_rig)
