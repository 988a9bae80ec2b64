# drivers/: CAN frames and buses, traces, CANopen master, CiA 402 drives, CiA 408 valves. POSIX only.
find_package(Threads REQUIRED)

jointd_library(jointd_drivers
  can/can_frame.cpp
  can/bus_state.cpp
  can/loopback_bus.cpp
  can/cannelloni_codec.cpp
  can/udp_bus.cpp
  can/socketcan_bus.cpp
  can/bus_uri.cpp
  trace/pcap_writer.cpp
  trace/candump_writer.cpp
  trace/trace_recorder.cpp
  util/realtime_thread.cpp
  util/pacer.cpp
  canopen/cob_id.cpp
  canopen/nmt.cpp
  canopen/heartbeat.cpp
  canopen/sync_producer.cpp
  canopen/emcy.cpp
  canopen/sdo_abort.cpp
  canopen/sdo_client.cpp
  canopen/process_data.cpp
  canopen/profile_object.cpp
  canopen/pdo.cpp
  canopen/boot_sequence.cpp
  canopen/master.cpp
  canopen/bus_budget.cpp
  canopen/scanner.cpp
  canopen/frame_text.cpp
  canopen/od_address.cpp
  cia402/objects.cpp
  cia402/power_state.cpp
  cia402/modes.cpp
  cia402/scaling.cpp
  cia402/drive.cpp
  cia408/objects.cpp
  cia408/device_state.cpp
  cia408/control_mode.cpp
  cia408/scaling.cpp
  cia408/valve.cpp
)
target_link_libraries(jointd_drivers PUBLIC Threads::Threads)
