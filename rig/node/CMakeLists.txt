# rig/node: simulated CiA 301/402 servo amplifiers and CiA 408 valves (object dictionary, SDO
# server, NMT, heartbeat, EMCY, PDOs, power / device state machines, cyclic modes with inner
# loops) over an AxisPlant; CiA 406 encoder nodes watching one.
jointd_library(jointd_rig_node
  object_dictionary.cpp sdo_server.cpp drive_state_machine.cpp axis_plant.cpp valve_state_machine.cpp valve_device.cpp drive_node.cpp arm_axes.cpp
  hydraulic_arm_axes.cpp)
target_link_libraries(jointd_rig_node PUBLIC jointd_drivers jointd_pid jointd_rig_plants)
