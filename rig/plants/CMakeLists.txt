jointd_library(jointd_rig_plants
  dc_motor.cpp encoder.cpp flexible_joint.cpp hydraulic_servo.cpp arm_plant.cpp hydraulic_arm.cpp)
target_link_libraries(jointd_rig_plants PUBLIC jointd_kinematics jointd_transmission jointd_tuning
  Eigen3::Eigen)
