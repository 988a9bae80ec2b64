jointd_library(jointd_config_core diagnostics.cpp yaml_node.cpp yaml_edit.cpp)
target_link_libraries(jointd_config_core PUBLIC yaml-cpp)

jointd_library(jointd_robot_config robot_loader.cpp)
target_link_libraries(jointd_robot_config PUBLIC jointd_config_core jointd_kinematics)
target_compile_definitions(jointd_robot_config PRIVATE
  JOINTD_INSTALL_ROBOTS_DIR="${CMAKE_INSTALL_PREFIX}/share/jointd/robots"
  JOINTD_SOURCE_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

jointd_library(jointd_transmission_config transmission_loader.cpp)
target_link_libraries(jointd_transmission_config PUBLIC jointd_config_core jointd_transmission)

jointd_library(jointd_canopen_config canopen_loader.cpp canopen_writer.cpp
  ini_reader.cpp eds_loader.cpp eds_drive_entry.cpp)
target_link_libraries(jointd_canopen_config PUBLIC jointd_config_core jointd_drivers)

jointd_library(jointd_plant_config plant_loader.cpp)
target_link_libraries(jointd_plant_config PUBLIC jointd_robot_config jointd_rig_plants)

# The rig's config (rig/ is added after config/; the target name resolves at generate time).
if(EXISTS ${PROJECT_SOURCE_DIR}/rig/plants/CMakeLists.txt)
  jointd_library(jointd_rig_config rig_loader.cpp)
  target_link_libraries(jointd_rig_config PUBLIC jointd_canopen_config jointd_plant_config jointd_rig_plants)
endif()
