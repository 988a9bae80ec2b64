jointd_fuzz(robot_yaml_fuzz robot_yaml_fuzz.cpp LIBS jointd_robot_config)
jointd_fuzz(transmission_fuzz transmission_fuzz.cpp LIBS jointd_transmission_config)
# EDS import (config/eds_loader, eds_drive_entry) and the rig's EDS nodes; seeds: the corpus.
#   build-fuzz/bin/eds_fuzz -max_total_time=120 -dict=fuzz/config/eds.dict /tmp/eds-corpus \
#         fuzz/config/corpus/eds
if(TARGET jointd_configured_rig)
  jointd_fuzz(eds_fuzz eds_fuzz.cpp LIBS jointd_configured_rig)
endif()
