jointd_test(test_tools_core json_test.cpp jsonl_test.cpp
            LIBS jointd_tools_core)

# End to end: runs the built jointctl (and a JSON Lines echo program for the interactive pipe
# test) as child processes over pipes.
add_executable(jsonl_echo jsonl_echo_main.cpp)
target_link_libraries(jsonl_echo PRIVATE jointd_tools_core)
set_target_properties(jsonl_echo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
jointd_target_warnings(jsonl_echo)

jointd_test(test_jointctl jointctl_test.cpp LIBS jointd_tools_core)
add_dependencies(test_jointctl jointctl jsonl_echo)
target_compile_definitions(test_jointctl PRIVATE
  JOINTCTL_PATH="$<TARGET_FILE:jointctl>"
  JSONL_ECHO_PATH="$<TARGET_FILE:jsonl_echo>"
  JOINTD_VERSION="${PROJECT_VERSION}")

# jointctl transmission, in process (its source compiled into the test).
jointd_test(test_transmission_command transmission_command_test.cpp
  ${PROJECT_SOURCE_DIR}/tools/transmission_command.cpp
  LIBS jointd_tools_core jointd_transmission_config jointd_robot_calculators jointd_units_table)

# jointctl fk / ik / jacobian / dynamics, in process.
jointd_test(test_robot_calculators robot_calculators_test.cpp LIBS jointd_robot_calculators)

# jointctl plan, in process.
jointd_test(test_plan_command plan_command_test.cpp ${PROJECT_SOURCE_DIR}/tools/plan_command.cpp
  LIBS jointd_tools_core jointd_planner)

# jointctl's DDS subcommands, in process, against a stand-in jointd in another process.
if(TARGET dds_bridge_helper)
  jointd_test(test_dds_commands dds_commands_test.cpp
    ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_commands jointd_dds_bridge)
  add_dependencies(test_dds_commands dds_bridge_helper jointctl)
  jointd_test(test_dds_json dds_json_test.cpp LIBS jointd_dds_commands)
  target_compile_definitions(test_dds_commands PRIVATE
    DDS_BRIDGE_HELPER_PATH="$<TARGET_FILE:dds_bridge_helper>" JOINTCTL_PATH="$<TARGET_FILE:jointctl>")
endif()

# jointctl jog (tools/motion_commands.cpp) as a program against jointd on its in-process rig.
jointd_test(test_motion_commands motion_commands_test.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_commands
  jointd_robot_config)
add_dependencies(test_motion_commands jointd jointctl)
target_compile_definitions(test_motion_commands PRIVATE
  JOINTD_PATH="$<TARGET_FILE:jointd>" JOINTCTL_PATH="$<TARGET_FILE:jointctl>")

# jointctl canopen eds and jointctl commission, the programs, against jointsim serving nodes from
# the EDS corpus (config/eds) and jointd booting them.
foreach(t eds_command commission_command)
  jointd_test(test_${t} ${t}_test.cpp LIBS jointd_canopen_config)
  add_dependencies(test_${t} jointctl jointsim jointd)
  target_compile_definitions(test_${t} PRIVATE JOINTCTL_PATH="$<TARGET_FILE:jointctl>")
endforeach()

# jointctl plot's panels layout (the rig's examples), the program.
jointd_test(test_plot_command plot_command_test.cpp)
add_dependencies(test_plot_command jointctl)
target_compile_definitions(test_plot_command PRIVATE JOINTCTL_PATH="$<TARGET_FILE:jointctl>")

# jointctl tune, in process (its source compiled into the test).
jointd_test(test_tune_command tune_command_test.cpp ${PROJECT_SOURCE_DIR}/tools/tune_command.cpp
  LIBS jointd_tools_core jointd_robot_calculators jointd_servo_gains)

# jointctl record / plot against jointd on its in-process rig (250 Hz and the 1 kHz PUMA).
jointd_test(test_record_command record_command_test.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_commands)
add_dependencies(test_record_command jointd jointctl)
target_compile_definitions(test_record_command PRIVATE
  JOINTD_PATH="$<TARGET_FILE:jointd>" JOINTCTL_PATH="$<TARGET_FILE:jointctl>")

# jointctl param (list, get, set, save) against jointd running hydraulic2 on its in-process rig.
jointd_test(test_param_command param_command_test.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_commands)
add_dependencies(test_param_command jointd jointctl)
target_compile_definitions(test_param_command PRIVATE
  JOINTD_PATH="$<TARGET_FILE:jointd>" JOINTCTL_PATH="$<TARGET_FILE:jointctl>")

# jointctl step against jointd on its in-process rig (the DC axis against (4-24)/(4-25)).
jointd_test(test_step_command step_command_test.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_commands)
add_dependencies(test_step_command jointd jointctl)
target_compile_definitions(test_step_command PRIVATE
  JOINTD_PATH="$<TARGET_FILE:jointd>" JOINTCTL_PATH="$<TARGET_FILE:jointctl>")
