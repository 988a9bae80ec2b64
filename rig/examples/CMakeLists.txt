# The rig's example programs (not part of jointd or jointsim): the book's waist example.
add_executable(waist_example waist_example_main.cpp)
target_link_libraries(waist_example PRIVATE jointd_rig_waist jointd_robot_config)
jointd_target_warnings(waist_example)
