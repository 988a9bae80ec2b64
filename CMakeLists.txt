cmake_minimum_required(VERSION 3.25)
project(jointd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JOINTD_WERROR "Treat warnings in project code as errors" ON)
option(JOINTD_ASAN "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(JOINTD_TSAN "Build with ThreadSanitizer" OFF)
option(JOINTD_TESTS "Build the tests" ON)
option(JOINTD_BENCH "Build the benchmarks" ON)
option(JOINTD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# Development aid while several people fill the tree at once: skip listed sources that do not
# exist yet instead of failing the configure step. Never set in CI.
option(JOINTD_DEV_SKIP_MISSING "Ignore listed source files that do not exist (development only)" OFF)

function(jointd_existing_sources out)
  set(result)
  foreach(src ${ARGN})
    if(NOT JOINTD_DEV_SKIP_MISSING OR IS_ABSOLUTE ${src} OR EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
      list(APPEND result ${src})
    endif()
  endforeach()
  if(NOT result)
    set(placeholder ${CMAKE_CURRENT_BINARY_DIR}/placeholder_empty.cpp)
    file(WRITE ${placeholder} "")
    set(result ${placeholder})
  endif()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

if(JOINTD_ASAN AND JOINTD_TSAN)
  message(FATAL_ERROR "JOINTD_ASAN and JOINTD_TSAN exclude each other")
endif()
if(JOINTD_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(JOINTD_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(JOINTD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "JOINTD_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation + ASan/UBSan for all project code; fuzz/ targets add libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(systemd REQUIRED IMPORTED_TARGET libsystemd)

# Project warnings; third-party headers come in through imported targets (SYSTEM).
function(jointd_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wcast-align -Wnull-dereference -Wdouble-promotion
                         -Wimplicit-fallthrough)
  if(JOINTD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Every library includes from the repository root: #include "kinematics/chain.hpp".
function(jointd_library name)
  jointd_existing_sources(sources ${ARGN})
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  jointd_target_warnings(${name})
endfunction()

# Folders join the build as they are filled (architecture.md's layout).
foreach(dir cli kinematics control drivers config rig protocol controller_config daemon daemon/dds tools
    systemd)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(JOINTD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JOINTD_BENCH)
  add_subdirectory(bench)
endif()
if(JOINTD_FUZZ)
  add_subdirectory(fuzz)
endif()

install(DIRECTORY config/robots/ DESTINATION share/jointd/robots FILES_MATCHING PATTERN "*.yaml")
# The documentation the unit's Documentation= and the README's links point at.
include(GNUInstallDirs)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
