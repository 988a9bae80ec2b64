add_library(jointd_drivers_test_support STATIC support/test_slave.cpp support/udp_slave_server.cpp)
target_link_libraries(jointd_drivers_test_support PUBLIC jointd_drivers jointd_rig_node)
jointd_target_warnings(jointd_drivers_test_support)

jointd_test(test_drivers_can
  can/can_frame_test.cpp
  can/bus_state_test.cpp
  can/cannelloni_codec_test.cpp
  can/loopback_bus_test.cpp
  can/bus_uri_test.cpp
  can/socketcan_bus_test.cpp
  LIBS jointd_drivers)

jointd_test(test_drivers_udp can/udp_bus_test.cpp canopen/master_udp_test.cpp
  LIBS jointd_drivers_test_support)

# Test slaves on a UDP port, for trying jointctl canopen / the daemon by hand.
add_executable(test_slave_server support/test_slave_server_main.cpp)
target_link_libraries(test_slave_server PRIVATE jointd_drivers_test_support)
set_target_properties(test_slave_server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
jointd_target_warnings(test_slave_server)

jointd_test(test_drivers_trace
  trace/pcap_writer_test.cpp
  trace/candump_writer_test.cpp
  trace/trace_recorder_test.cpp
  LIBS jointd_drivers)

jointd_test(test_drivers_canopen
  canopen/nmt_test.cpp
  canopen/heartbeat_test.cpp
  canopen/emcy_test.cpp
  canopen/sync_producer_test.cpp
  canopen/pdo_test.cpp
  canopen/sdo_client_test.cpp
  canopen/boot_sequence_test.cpp
  canopen/master_test.cpp
  canopen/bus_budget_test.cpp
  canopen/scanner_test.cpp
  canopen/frame_text_test.cpp
  canopen/od_address_test.cpp
  LIBS jointd_drivers_test_support)

jointd_test(test_drivers_cia402
  cia402/power_state_test.cpp
  cia402/scaling_test.cpp
  cia402/drive_test.cpp
  cia402/objects_test.cpp
  LIBS jointd_drivers_test_support)

jointd_test(test_drivers_cia408
  cia408/device_state_test.cpp
  cia408/scaling_test.cpp
  cia408/valve_test.cpp
  LIBS jointd_drivers)

jointd_test(test_drivers_tshark trace/tshark_decode_test.cpp LIBS jointd_drivers_test_support)

# jointctl canopen end to end (needs the jointctl framework from tools/).
if(TARGET jointd_tools_core)
  jointd_test(test_drivers_jointctl_canopen canopen_command_test.cpp
    ${PROJECT_SOURCE_DIR}/tools/canopen_command.cpp ${PROJECT_SOURCE_DIR}/tools/canopen_io.cpp
    ${PROJECT_SOURCE_DIR}/tools/eds_command.cpp
    LIBS jointd_drivers_test_support jointd_tools_core jointd_canopen_config)
endif()

# Interoperability with the rig's independently written drives (needs jointsim and the loader).
if(TARGET jointsim AND TARGET jointd_canopen_config)
  jointd_test(test_drivers_jointsim_interop canopen/jointsim_interop_test.cpp
    LIBS jointd_drivers_test_support jointd_canopen_config)
  add_dependencies(test_drivers_jointsim_interop jointsim)
endif()

jointd_test(test_drivers_util util/doorbell_test.cpp util/pacer_test.cpp LIBS jointd_drivers)
