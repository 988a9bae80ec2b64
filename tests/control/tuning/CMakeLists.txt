# The book's models against the rig's plants (issue 12 part 4): the tests close loops on
# rig/plants and linearise them numerically, independent of the formulas.
jointd_test(test_tuning dc_position_loop_test.cpp hydraulic_position_loop_test.cpp
  structural_resonance_test.cpp step_response_test.cpp LIBS jointd_tuning jointd_rig_plants jointd_plant_config)
