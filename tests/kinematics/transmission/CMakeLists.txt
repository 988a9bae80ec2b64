jointd_test(test_transmission
  compliance_test.cpp
  coupling_test.cpp
  encoder_test.cpp
  linear_actuator_linkage_test.cpp
  reducer_test.cpp
  transmission_limits_test.cpp
  transmission_test.cpp
  LIBS jointd_transmission)

if(TARGET jointd_robot_config)
  jointd_test(test_transmission_robots shipped_robots_test.cpp
    LIBS jointd_transmission_config jointd_robot_config)
endif()
