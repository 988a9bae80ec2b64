# The daemon's DDS bridge thread (docs/dds.md) over ControllerPort, and its decoding of incoming
# commands; the participant, topics and conversions are the protocol's (protocol/dds/).
jointd_library(jointd_dds_bridge bridge.cpp command_decode.cpp)
target_link_libraries(jointd_dds_bridge PUBLIC jointd_protocol_dds jointd_command_check
  jointd_recorder)
