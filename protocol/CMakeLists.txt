# The protocol between jointd and its clients (docs/dds.md): the controller's interface types
# (states, commands and acks, status, events, parameters, the port, the recorder's sample), and
# in idl/ and dds/ their DDS form. The daemon and jointctl both link it; it needs no planner.
jointd_library(jointd_protocol command.cpp controller_port.cpp controller_state.cpp event.cpp
  record_sample.cpp)
# safety: FaultKind's names; drivers: what an EMCY code means (describe(Event)); Eigen: kMaxJoints
# (kinematics/types.hpp, header only).
target_link_libraries(jointd_protocol PUBLIC jointd_safety jointd_drivers Eigen3::Eigen)

add_subdirectory(idl)
add_subdirectory(dds)
