jointd_test(test_check_config check_config_test.cpp LIBS jointd_check_config)
jointd_test(test_controller controller_test.cpp controller_config_test.cpp
  controller_threads_test.cpp LIBS jointd_controller
  jointd_in_process_rig)
# Cartesian moves on the rig (ISO 9283 figures: docs/benchmarks.md).
jointd_test(test_controller_cartesian controller_cartesian_test.cpp cartesian_motion_test.cpp
  LIBS jointd_controller jointd_in_process_rig)
jointd_test(test_valve_axis valve_axis_test.cpp LIBS jointd_controller jointd_in_process_rig)
# Every fault kind x PUMA 560 / YG-1 on the rig (docs/safety.md, the fault matrix).
jointd_test(test_controller_fault_matrix controller_fault_matrix_test.cpp LIBS jointd_controller
  jointd_in_process_rig)
# The step test (CommandKind::kStep) on the rig's DC axis against (4-24)/(4-25).
jointd_test(test_controller_step controller_step_test.cpp LIBS jointd_controller
  jointd_in_process_rig jointd_servo_gains)
# Runs the programs: needs jointd, jointsim and jointctl built first.
jointd_test(test_jointd_process jointd_process_test.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_tools_core jointd_dds_commands)
add_dependencies(test_jointd_process jointd jointsim jointctl)
target_compile_definitions(test_jointd_process PRIVATE JOINTD_VERSION="${PROJECT_VERSION}")
jointd_test(test_command_check command_check_test.cpp LIBS jointd_command_check)
jointd_test(test_realtime_loop realtime_loop_test.cpp LIBS jointd_daemon_run)
jointd_test(test_logging_port logging_port_test.cpp LIBS jointd_daemon_run)

# Eigen's own heap check around the controller's cycle: the arm's libraries (kinematics,
# transmission, servo, controller and its configuration) compiled again with assertions and
# EIGEN_RUNTIME_NO_MALLOC.
set(eigen_checked_sources)
foreach(lib jointd_kinematics jointd_transmission jointd_servo jointd_cartesian jointd_controller_config
    jointd_controller)
  get_target_property(srcs ${lib} SOURCES)
  get_target_property(dir ${lib} SOURCE_DIR)
  foreach(s ${srcs})
    list(APPEND eigen_checked_sources ${dir}/${s})
  endforeach()
endforeach()
jointd_test(test_controller_eigen_no_malloc controller_eigen_no_malloc_test.cpp
  ${eigen_checked_sources} LIBS jointd_in_process_rig jointd_command_check jointd_planner
  jointd_pid jointd_safety jointd_drivers jointd_robot_config jointd_transmission_config
  jointd_canopen_config)
target_compile_definitions(test_controller_eigen_no_malloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_controller_eigen_no_malloc PRIVATE -UNDEBUG)
jointd_test(test_startup startup_test.cpp LIBS jointd_check_config jointd_controller
  jointd_in_process_rig)
jointd_test(test_recorder recorder_test.cpp LIBS jointd_recorder jointd_controller
  jointd_in_process_rig)
# Live parameters (jointctl param): checked as the file is, applied between two cycles.
jointd_test(test_live_parameters params/live_parameters_test.cpp LIBS jointd_live_params
  jointd_in_process_rig)
