# The DDS edge: command decoding (no sockets), participants (QoS and announced locators), the bridge
# with in-process clients, and one bridge in a separate process.
# Commands off the wire: decoded for the controller, or refused with a reason.
jointd_test(test_dds_command_decode command_decode_test.cpp LIBS jointd_protocol_dds jointd_dds_bridge)
jointd_test(test_dds_bridge bridge_test.cpp ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_bridge jointd_dds_commands)

# A stand-in jointd (bridge on a fake controller) in its own process, for the cross-process
# tests (here and tests/tools) and bench/dds.
add_executable(dds_bridge_helper bridge_helper_main.cpp ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp)
target_link_libraries(dds_bridge_helper PRIVATE jointd_dds_bridge)
set_target_properties(dds_bridge_helper PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
jointd_target_warnings(dds_bridge_helper)

jointd_test(test_dds_bridge_process bridge_process_test.cpp ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_commands)
add_dependencies(test_dds_bridge_process dds_bridge_helper)
target_compile_definitions(test_dds_bridge_process PRIVATE
  DDS_BRIDGE_HELPER_PATH="$<TARGET_FILE:dds_bridge_helper>")

# Optional wire check (SKIPPED without tshark / capture rights): zero non-loopback packets.
jointd_test(test_dds_loopback_capture loopback_capture_test.cpp ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_dds_commands)
add_dependencies(test_dds_loopback_capture dds_bridge_helper)
target_compile_definitions(test_dds_loopback_capture PRIVATE
  DDS_BRIDGE_HELPER_PATH="$<TARGET_FILE:dds_bridge_helper>")

# Named controllers and DDS Security end to end: jointd and jointctl as programs (security
# with the test bench scripts/security-init.sh makes; the capture SKIPPED without tshark).
jointd_test(test_dds_presence_process presence_process_test.cpp LIBS jointd_tools_core)
add_dependencies(test_dds_presence_process jointd jointctl)
jointd_test(test_dds_security_process security_process_test.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp LIBS jointd_protocol_dds jointd_tools_core)
add_dependencies(test_dds_security_process jointd jointctl)
