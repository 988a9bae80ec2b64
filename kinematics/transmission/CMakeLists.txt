jointd_library(jointd_transmission
  compliance.cpp
  coupling.cpp
  encoder.cpp
  reducer.cpp
  result.cpp
  transmission.cpp
  transmission_limits.cpp)
target_link_libraries(jointd_transmission PUBLIC Eigen3::Eigen)
