jointd_library(jointd_safety supervisor.cpp reaction.cpp)
target_link_libraries(jointd_safety PUBLIC Eigen3::Eigen)
