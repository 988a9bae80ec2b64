# The checks a command passes before it reaches the loop, and the sentence of an ack (the bridge
# and the controller's port); the planner's and the Cartesian planner's refusals by name.
jointd_library(jointd_command_check command_check.cpp)
target_link_libraries(jointd_command_check PUBLIC jointd_protocol jointd_planner jointd_cartesian)

# The per-cycle recorder's ring (daemon/recorder.hpp): the loop pushes, the DDS bridge drains.
jointd_library(jointd_recorder recorder.cpp)
target_link_libraries(jointd_recorder PUBLIC jointd_protocol jointd_drivers)

jointd_library(jointd_check_config check_config.cpp)
target_link_libraries(jointd_check_config PUBLIC jointd_startup jointd_protocol_dds)

jointd_library(jointd_controller controller.cpp node_recovery.cpp
  valve_axis.cpp cartesian_planner.cpp
  cartesian_motion.cpp
  controller_cartesian.cpp)
target_link_libraries(jointd_controller PUBLIC jointd_controller_config jointd_protocol
  jointd_command_check jointd_servo jointd_safety
  jointd_planner jointd_cartesian jointd_drivers jointd_robot_config jointd_transmission_config jointd_canopen_config
  jointd_plant_config)

jointd_library(jointd_in_process_rig in_process_rig.cpp)
target_link_libraries(jointd_in_process_rig PUBLIC jointd_configured_rig jointd_drivers)

# Live parameters (jointctl param): checked as the file is, off the loop (daemon/params).
jointd_library(jointd_live_params params/live_parameters.cpp params/parameter_port.cpp)
target_link_libraries(jointd_live_params PUBLIC jointd_servo_gains jointd_controller jointd_cli)

# What start-up and --check-config both load and check (daemon/startup.hpp).
jointd_library(jointd_startup startup.cpp)
target_link_libraries(jointd_startup PUBLIC jointd_units_table jointd_servo_gains jointd_controller jointd_in_process_rig jointd_drivers)

jointd_library(jointd_daemon_run daemon_run.cpp realtime_loop.cpp logging_port.cpp)
target_link_libraries(jointd_daemon_run PUBLIC jointd_startup jointd_recorder jointd_live_params
  jointd_dds_bridge jointd_drivers PkgConfig::systemd Threads::Threads)

# sanitizer_options.cpp: Fast DDS 2.9.1 under ASan/TSan (it only works linked into the program).
add_executable(jointd jointd_main.cpp ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp)
target_compile_definitions(jointd PRIVATE JOINTD_VERSION="${PROJECT_VERSION}")
target_link_libraries(jointd PRIVATE jointd_check_config jointd_daemon_run jointd_cli)
jointd_target_warnings(jointd)
install(TARGETS jointd RUNTIME DESTINATION bin)
