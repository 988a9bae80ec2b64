# DDS types (docs/dds.md): C++ generated from the IDL by fastddsgen at build time, into the build
# tree (never committed). Consumers include "protocol/idl/jointd_msgs.h",
# "protocol/idl/ros2_joint_statePubSubTypes.h".
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(jointd_idl_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(jointd_idl_out ${jointd_idl_root}/protocol/idl)
set(jointd_idl_sources)
foreach(name ros2_joint_state jointd_msgs jointd_record)
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  set(outputs ${jointd_idl_out}/${name}.h ${jointd_idl_out}/${name}.cxx
              ${jointd_idl_out}/${name}PubSubTypes.h ${jointd_idl_out}/${name}PubSubTypes.cxx)
  # fastddsgen does not create its output directory, keeps stale files without -replace, and
  # treats IDL as case-insensitive unless -cs (dds-loopback.md). It exits 1 on IDL errors (with a
  # Java NullPointerException as the only message: look for IDL keywords used as names).
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${jointd_idl_out}
    COMMAND ${CMAKE_COMMAND} -E remove -f ${outputs}
    COMMAND ${FASTDDSGEN} -replace -cs -d ${jointd_idl_out} ${idl}
    DEPENDS ${idl}
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND jointd_idl_sources ${jointd_idl_out}/${name}.cxx ${jointd_idl_out}/${name}PubSubTypes.cxx)
endforeach()

# Generated code: not held to the project's warning flags; SYSTEM so its headers do not trip
# -Werror in the code that includes them.
add_library(jointd_idl STATIC ${jointd_idl_sources})
target_include_directories(jointd_idl SYSTEM PUBLIC ${jointd_idl_root})
target_include_directories(jointd_idl PRIVATE ${jointd_idl_out})
target_link_libraries(jointd_idl PUBLIC fastrtps fastcdr)
