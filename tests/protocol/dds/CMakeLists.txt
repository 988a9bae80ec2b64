# The protocol's DDS participants: QoS and announced locators (loopback only).
jointd_test(test_dds_participant participant_test.cpp ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_protocol_dds)
# Status, joint states, events and acks onto the wire (no sockets).
jointd_test(test_dds_convert convert_test.cpp LIBS jointd_protocol_dds)
# The QoS of every topic kind, both ends (no shared-memory delivery).
jointd_test(test_dds_topics topics_test.cpp LIBS jointd_protocol_dds)
