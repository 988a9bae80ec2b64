# DDS across two processes (needs the tests' stand-in daemon, tests/daemon/dds).
if(TARGET dds_bridge_helper)
  jointd_bench(bench_dds dds_latency_bench.cpp LIBS jointd_dds_commands)
  add_dependencies(bench_dds dds_bridge_helper)
  target_compile_definitions(bench_dds PRIVATE
    DDS_BRIDGE_HELPER_PATH="$<TARGET_FILE:dds_bridge_helper>")
endif()

# jointctl stop against jointd, one fresh process per run (a plain program printing a table).
if(TARGET jointd AND TARGET jointctl)
  add_executable(bench_stop stop_latency_bench.cpp)
  target_include_directories(bench_stop PRIVATE ${PROJECT_SOURCE_DIR})
  jointd_target_warnings(bench_stop)
  add_dependencies(bench_stop jointd jointctl)
  target_compile_definitions(bench_stop PRIVATE JOINTD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
endif()
