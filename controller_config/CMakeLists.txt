# What the controller runs on, read and checked from the robot file (ControllerConfig), which of
# its keys may change live (the parameter table, Tunables), and the tables derived from it offline
# (units and signs, the gains from the book's models). jointd (start-up, --check-config, live
# parameters) and jointctl (param save, transmission --units, tune, step) both read the file so.
jointd_library(jointd_controller_config controller_config.cpp param_table.cpp tunables.cpp)
target_link_libraries(jointd_controller_config PUBLIC jointd_servo jointd_safety jointd_kinematics
  jointd_drivers jointd_robot_config jointd_transmission_config jointd_canopen_config
  jointd_plant_config)

# The units-and-signs table (--check-config, jointctl transmission --units).
jointd_library(jointd_units_table units_table.cpp)
target_link_libraries(jointd_units_table PUBLIC jointd_controller_config)
# The gain table from the book's models (--check-config, jointctl tune).
jointd_library(jointd_servo_gains servo_gains.cpp)
target_link_libraries(jointd_servo_gains PUBLIC jointd_units_table jointd_tuning jointd_rig_plants)
