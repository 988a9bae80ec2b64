jointd_test(test_supervisor supervisor_test.cpp LIBS jointd_safety)
