# The DDS edge's shared half (docs/dds.md): loopback-only participants, presence, security, topic
# QoS, conversions between the protocol's structs and the DDS samples. Clients (jointctl) link
# jointd_protocol_dds only; the bridge thread is the daemon's (daemon/dds/).
jointd_library(jointd_protocol_dds participant.cpp presence.cpp security.cpp topics.cpp convert.cpp
  record_convert.cpp)
# OpenSSL: the library of Fast DDS's security plugins (libfastrtps-dev depends on libssl-dev);
# security.cpp makes their checks first, to name the file a refusal is about.
find_package(OpenSSL REQUIRED)
target_link_libraries(jointd_protocol_dds PUBLIC jointd_idl jointd_protocol fastrtps fastcdr
  PRIVATE OpenSSL::Crypto)
