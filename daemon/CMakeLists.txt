# The controller's interface types (commands, acks, status, events): plain structs shared by the
# loop, the DDS bridge and jointctl.
jointd_library(jointd_daemon_api api/controller_state.cpp api/command.cpp api/event.cpp
  api/command_check.cpp)
target_link_libraries(jointd_daemon_api PUBLIC jointd_planner jointd_cartesian jointd_safety
  jointd_drivers)

# The per-cycle recorder's ring (daemon/recorder.hpp): the loop pushes, the DDS bridge drains.
jointd_library(jointd_recorder recorder.cpp)
target_link_libraries(jointd_recorder PUBLIC jointd_daemon_api jointd_drivers)

jointd_library(jointd_check_config check_config.cpp)
target_link_libraries(jointd_check_config PUBLIC jointd_startup jointd_dds_core)

jointd_library(jointd_controller controller_config.cpp controller.cpp node_recovery.cpp
  valve_axis.cpp params/tunables.cpp params/param_table.cpp cartesian_planner.cpp
  cartesian_motion.cpp
  controller_cartesian.cpp)
target_link_libraries(jointd_controller PUBLIC jointd_daemon_api jointd_servo jointd_safety
  jointd_planner jointd_cartesian jointd_drivers jointd_robot_config jointd_transmission_config jointd_canopen_config
  jointd_plant_config)

jointd_library(jointd_in_process_rig in_process_rig.cpp)
target_link_libraries(jointd_in_process_rig PUBLIC jointd_configured_rig jointd_drivers)

# What start-up and --check-config both load and check (daemon/startup.hpp).
# The units-and-signs table (--check-config, jointctl transmission --units).
jointd_library(jointd_units_table units_table.cpp)
target_link_libraries(jointd_units_table PUBLIC jointd_controller)
# The gain table from the book's models (--check-config, jointctl tune).
jointd_library(jointd_servo_gains servo_gains.cpp)
target_link_libraries(jointd_servo_gains PUBLIC jointd_units_table jointd_tuning jointd_rig_plants)

# Live parameters (jointctl param): checked as the file is, off the loop (daemon/params).
jointd_library(jointd_live_params params/live_parameters.cpp params/parameter_port.cpp)
target_link_libraries(jointd_live_params PUBLIC jointd_servo_gains jointd_controller jointd_cli)

jointd_library(jointd_startup startup.cpp)
target_link_libraries(jointd_startup PUBLIC jointd_units_table jointd_servo_gains jointd_controller jointd_in_process_rig jointd_drivers)

jointd_library(jointd_daemon_run daemon_run.cpp realtime_loop.cpp logging_port.cpp)
target_link_libraries(jointd_daemon_run PUBLIC jointd_startup jointd_recorder jointd_live_params
  jointd_dds_bridge jointd_drivers PkgConfig::systemd Threads::Threads)

# sanitizer_options.cpp: Fast DDS 2.9.1 under ASan/TSan (it only works linked into the program).
add_executable(jointd jointd_main.cpp dds/sanitizer_options.cpp)
target_compile_definitions(jointd PRIVATE JOINTD_VERSION="${PROJECT_VERSION}")
target_link_libraries(jointd PRIVATE jointd_check_config jointd_daemon_run jointd_tools_core)
jointd_target_warnings(jointd)
install(TARGETS jointd RUNTIME DESTINATION bin)
