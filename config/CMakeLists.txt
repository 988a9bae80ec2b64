jointd_library(jointd_config_core diagnostics.cpp yaml_node.cpp yaml_edit.cpp robot_file.cpp)
target_link_libraries(jointd_config_core PUBLIC jointd_cli yaml-cpp)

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
