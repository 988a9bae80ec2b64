jointd_test(test_config_core yaml_node_test.cpp yaml_edit_test.cpp LIBS jointd_config_core)
jointd_test(test_robot_config robot_loader_test.cpp LIBS jointd_robot_config)

jointd_test(test_transmission_config transmission_loader_test.cpp LIBS jointd_transmission_config)
jointd_test(test_canopen_config canopen_loader_test.cpp LIBS jointd_canopen_config)

# EDS import: the INI reader, the CiA 306 loader, the drive entry from an EDS, the entry writer.
jointd_test(test_eds_config ini_reader_test.cpp eds_loader_test.cpp eds_drive_entry_test.cpp
  canopen_writer_test.cpp LIBS jointd_canopen_config)
