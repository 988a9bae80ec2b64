# The protocol's DDS participants: QoS and announced locators (loopback only).
jointd_test(test_dds_participant participant_test.cpp ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_protocol_dds)
