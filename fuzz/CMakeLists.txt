# libFuzzer targets, built only with -DJOINTD_FUZZ=ON and clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DJOINTD_FUZZ=ON \
#         -DJOINTD_TESTS=OFF -DJOINTD_BENCH=OFF
#   cmake --build build-fuzz --target json_fuzz
#   build-fuzz/bin/json_fuzz -max_total_time=120 -dict=fuzz/tools/json.dict \
#         /tmp/json-corpus fuzz/tools/corpus/json
# All project code is compiled with coverage instrumentation and ASan/UBSan when JOINTD_FUZZ is
# on (top-level CMakeLists.txt); the targets here add libFuzzer's main.
# Each fuzz/<folder>/CMakeLists.txt adds its targets with jointd_fuzz(name source... LIBS lib...).
function(jointd_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${F_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  jointd_target_warnings(${name})
endfunction()

foreach(dir tools drivers config rig dds daemon)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
