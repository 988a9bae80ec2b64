# DDS across two processes (needs the tests' stand-in daemon, tests/daemon/dds).
if(TARGET dds_bridge_helper)
  jointd_bench(bench_dds dds_latency_bench.cpp LIBS jointd_dds_commands)
  add_dependencies(bench_dds dds_bridge_helper)
  target_compile_definitions(bench_dds PRIVATE
    DDS_BRIDGE_HELPER_PATH="$<TARGET_FILE:dds_bridge_helper>")
endif()
