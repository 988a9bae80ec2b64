jointd_test(test_cli args_test.cpp suggest_test.cpp joint_option_test.cpp LIBS jointd_cli)
