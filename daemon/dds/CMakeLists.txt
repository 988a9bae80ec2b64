# The DDS edge (docs/dds.md): loopback-only participants, topic QoS, conversions between the
# controller's structs and the DDS samples, and the bridge thread. Clients (jointctl) link
# jointd_dds_core only.
jointd_library(jointd_dds_core participant.cpp topics.cpp convert.cpp record_convert.cpp)
target_link_libraries(jointd_dds_core PUBLIC jointd_idl jointd_daemon_api jointd_recorder fastrtps fastcdr)

jointd_library(jointd_dds_bridge bridge.cpp)
target_link_libraries(jointd_dds_bridge PUBLIC jointd_dds_core)
