# Cartesian moves of the tool: path segments, IK along them, timing within every joint limit,
# following in the cycle (docs/cartesian.md).
jointd_library(jointd_cartesian result.cpp segment.cpp arm_ik.cpp joint_rates.cpp
  path_timing.cpp path_follower.cpp twist_jog.cpp blend.cpp)
target_link_libraries(jointd_cartesian PUBLIC jointd_kinematics jointd_planner)
