add_subdirectory(plants)
add_subdirectory(node)
add_subdirectory(sim)
add_subdirectory(waist)
add_subdirectory(examples)

# jointsim: the rig as a program (lands in build/bin/).
add_executable(jointsim jointsim.cpp)
target_link_libraries(jointsim PRIVATE jointd_configured_rig)
jointd_target_warnings(jointsim)
