jointd_bench(bench_controller controller_bench.cpp LIBS jointd_controller jointd_in_process_rig
  jointd_recorder)
target_compile_definitions(bench_controller PRIVATE JOINTD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The loop's first second vs its later ones, before/after prepare_loop_thread (a plain program
# printing a table; docs/benchmarks.md).
add_executable(bench_loop_startup loop_startup_bench.cpp
  ${PROJECT_SOURCE_DIR}/protocol/dds/sanitizer_options.cpp)
target_link_libraries(bench_loop_startup PRIVATE jointd_daemon_run)
jointd_target_warnings(bench_loop_startup)
