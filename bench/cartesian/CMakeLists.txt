jointd_bench(bench_cartesian cartesian_bench.cpp LIBS jointd_cartesian jointd_robot_config)
target_compile_definitions(bench_cartesian PRIVATE JOINTD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
