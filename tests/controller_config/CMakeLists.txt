# The controller's reading of the robot file: the units table and the gains from the models.
jointd_test(test_units_table units_table_test.cpp LIBS jointd_units_table jointd_check_config)
jointd_test(test_servo_gains servo_gains_test.cpp LIBS jointd_servo_gains jointd_check_config)
