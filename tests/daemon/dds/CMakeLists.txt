# The DDS edge: conversions (no sockets), participants (QoS and announced locators), the bridge
# with in-process clients, and one bridge in a separate process.
jointd_test(test_dds_convert convert_test.cpp LIBS jointd_dds_core)
jointd_test(test_dds_participant participant_test.cpp LIBS jointd_dds_core)
jointd_test(test_dds_bridge bridge_test.cpp LIBS jointd_dds_bridge jointd_dds_commands)
