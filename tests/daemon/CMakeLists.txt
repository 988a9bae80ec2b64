jointd_test(test_check_config check_config_test.cpp LIBS jointd_check_config)
jointd_test(test_controller controller_test.cpp LIBS jointd_controller jointd_in_process_rig)
# Runs the programs: needs jointd, jointsim and jointctl built first.
jointd_test(test_jointd_process jointd_process_test.cpp LIBS jointd_tools_core)
add_dependencies(test_jointd_process jointd jointsim jointctl)
jointd_test(test_command_check api/command_check_test.cpp LIBS jointd_daemon_api)
