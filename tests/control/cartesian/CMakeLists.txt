jointd_test(test_cartesian segment_test.cpp joint_rates_test.cpp path_timing_test.cpp
  path_follower_test.cpp result_test.cpp LIBS jointd_cartesian jointd_robot_config)
