# The waist example program: the CSVs it writes are what jointctl plot draws (docs/rig.md).
jointd_test(test_rig_examples waist_example_main_test.cpp)
add_dependencies(test_rig_examples waist_example)
target_compile_definitions(test_rig_examples PRIVATE WAIST_EXAMPLE_PATH="$<TARGET_FILE:waist_example>")
