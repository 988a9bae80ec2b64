jointd_test(test_plant_config plant_loader_test.cpp LIBS jointd_plant_config)
jointd_test(test_rig_plants
  dc_motor_test.cpp encoder_test.cpp flexible_joint_test.cpp hydraulic_servo_test.cpp
  arm_plant_test.cpp hydraulic_arm_test.cpp stability_test.cpp
  LIBS jointd_rig_plants jointd_plant_config jointd_transmission_config jointd_robot_config)
