# The worked example of docs/robot-description.md, taken from the Markdown at test time: it
# passes --check-config and moves on the in-process rig (runs jointd and jointctl).
jointd_test(test_robot_description robot_description_test.cpp LIBS jointd_controller
  jointd_in_process_rig jointd_tools_core)
add_dependencies(test_robot_description jointd jointctl)
