# control/: one add_subdirectory per component.
add_subdirectory(planner)
add_subdirectory(pid)
add_subdirectory(servo)
add_subdirectory(safety)
add_subdirectory(tuning)
add_subdirectory(cartesian)
