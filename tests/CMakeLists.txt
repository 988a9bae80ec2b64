find_package(GTest REQUIRED)
include(GoogleTest)

add_library(jointd_test_support STATIC support/alloc_counter.cpp)
target_include_directories(jointd_test_support PUBLIC ${PROJECT_SOURCE_DIR})
jointd_target_warnings(jointd_test_support)

# jointd_test(NAME SOURCES... LIBS lib...): one gtest binary, each test a ctest entry.
function(jointd_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  jointd_existing_sources(sources ${T_UNPARSED_ARGUMENTS})
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${T_LIBS} jointd_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE JOINTD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             JOINTD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  jointd_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

jointd_test(test_support support/alloc_counter_test.cpp support/sweep_size_test.cpp)

# The folder graph: no cycle among the library folders, no include from config/ into rig/.
add_test(NAME folder_includes COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/folder_includes.cmake)

foreach(dir cli kinematics control drivers config rig protocol/dds controller_config daemon daemon/dds tools
    systemd scripts docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
