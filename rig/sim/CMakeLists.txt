# rig/sim: the rig's drive nodes on one bus in lock-step virtual time or paced by the wall
# clock, with fault injection.
jointd_library(jointd_rig_sim rig.cpp fault.cpp)
target_link_libraries(jointd_rig_sim PUBLIC jointd_rig_node)

# The rig a robot file describes (jointsim, jointd's in-process rig).
jointd_library(jointd_configured_rig rig_loader.cpp configured_rig.cpp default_plant.cpp eds_node.cpp)
target_link_libraries(jointd_configured_rig PUBLIC jointd_rig_sim jointd_canopen_config
  jointd_plant_config jointd_transmission_config jointd_robot_config)
