jointd_library(jointd_planner
  polynomial_roots.cpp
  profile.cpp
  velocity_change.cpp
  brake.cpp
  extremal_profiles.cpp
  four_ramp_family.cpp
  fixed_duration_profile.cpp
  trajectory.cpp
  input_validation.cpp
  trajectory_calculator.cpp
  planner.cpp
  path_stop.cpp
  zoned_profile.cpp
  result.cpp)
target_link_libraries(jointd_planner PUBLIC Eigen3::Eigen)
