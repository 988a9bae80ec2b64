jointd_library(jointd_tuning dc_position_loop.cpp hydraulic_position_loop.cpp step_response.cpp
  structural_resonance.cpp)
