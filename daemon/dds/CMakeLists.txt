# The DDS edge (docs/dds.md): loopback-only participants, topic QoS, conversions between the
# controller's structs and the DDS samples, and the bridge thread. Clients (jointctl) link
# jointd_dds_core only.
jointd_library(jointd_dds_core participant.cpp presence.cpp security.cpp topics.cpp convert.cpp
  record_convert.cpp)
# OpenSSL: the library of Fast DDS's security plugins (libfastrtps-dev depends on libssl-dev);
# security.cpp makes their checks first, to name the file a refusal is about.
find_package(OpenSSL REQUIRED)
target_link_libraries(jointd_dds_core PUBLIC jointd_idl jointd_daemon_api jointd_recorder fastrtps
  fastcdr PRIVATE OpenSSL::Crypto)

jointd_library(jointd_dds_bridge bridge.cpp)
target_link_libraries(jointd_dds_bridge PUBLIC jointd_dds_core)
