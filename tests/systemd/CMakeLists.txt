add_test(NAME systemd_unit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(systemd_unit PROPERTIES SKIP_RETURN_CODE 77)
