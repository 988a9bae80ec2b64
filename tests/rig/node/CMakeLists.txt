jointd_test(test_rig_node
  sdo_server_test.cpp drive_state_machine_test.cpp drive_node_test.cpp
  valve_state_machine_test.cpp valve_device_test.cpp
  LIBS jointd_rig_sim)
if(TARGET jointd_plant_config)
  jointd_test(test_rig_arm_axes arm_axes_test.cpp LIBS jointd_rig_sim jointd_plant_config)
endif()
