jointd_library(jointd_rig_plants
  dc_motor.cpp encoder.cpp flexible_joint.cpp hydraulic_servo.cpp arm_plant.cpp hydraulic_arm.cpp)
target_link_libraries(jointd_rig_plants PUBLIC jointd_kinematics jointd_transmission jointd_tuning
  Eigen3::Eigen)
# The readers of the robot file's drives: plants: section (the plants' parameters).
jointd_library(jointd_plant_config plant_loader.cpp)
target_link_libraries(jointd_plant_config PUBLIC jointd_rig_plants jointd_robot_config)
