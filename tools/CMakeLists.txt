# jointctl: the operator CLI (interfaces.md) and its framework library.
jointd_library(jointd_tools_core json.cpp jsonl.cpp)
target_link_libraries(jointd_tools_core PUBLIC jointd_cli nlohmann_json::nlohmann_json Eigen3::Eigen)

# The robot calculators (fk, ik, jacobian, dynamics), a library so tests run them in process.
jointd_library(jointd_robot_calculators robot_input.cpp fk_command.cpp ik_command.cpp
  jacobian_command.cpp dynamics_command.cpp)
target_link_libraries(jointd_robot_calculators PUBLIC jointd_tools_core jointd_robot_config jointd_kinematics)

# The DDS client subcommands (status, events, enable ... move, jog): a library so tests run them
# in process against a bridge. The offline calculators above do not depend on DDS.
jointd_library(jointd_dds_commands dds_client.cpp dds_json.cpp status_command.cpp
  events_command.cpp list_command.cpp motion_commands.cpp record_command.cpp record_file.cpp
  mcap_writer.cpp param_command.cpp)
target_link_libraries(jointd_dds_commands PUBLIC jointd_tools_core jointd_protocol_dds jointd_drivers
  jointd_controller_config)

# jointctl plot's drawing script, embedded (tools/plot_record.py; python3-matplotlib runs it).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_record.py JOINTD_PLOT_SCRIPT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS plot_record.py)
configure_file(plot_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tools/plot_script.hpp @ONLY)

add_executable(jointctl jointctl.cpp commands.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp)  # Fast DDS under JOINTD_ASAN
jointd_target_warnings(jointctl)
# To add a subcommand: its source file to this list and its library to the next (one line each);
# the declaration and table row go in commands.hpp / commands.cpp.
target_sources(jointctl PRIVATE
  version_command.cpp
  transmission_command.cpp
  plan_command.cpp
  canopen_command.cpp
  canopen_io.cpp
  eds_command.cpp
  commission_command.cpp
  tune_command.cpp
  plot_command.cpp
  step_command.cpp
)
target_include_directories(jointctl PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(jointctl PRIVATE
  jointd_tools_core
  jointd_config_core
  jointd_transmission_config jointd_robot_config jointd_robot_calculators
  jointd_planner
  jointd_drivers
  jointd_canopen_config
  jointd_dds_commands
  jointd_units_table
  jointd_servo_gains
)
set_source_files_properties(version_command.cpp PROPERTIES
  COMPILE_DEFINITIONS "JOINTD_VERSION=\"${PROJECT_VERSION}\"")
install(TARGETS jointctl RUNTIME DESTINATION bin)
