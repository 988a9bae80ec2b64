# The jointd/command decoder: CDR bytes off the network -> generated deserializer -> from_msg.
# Seeds (corpus/dds_command): an enable, a move through two waypoints and a jog, serialized with
# CommandPubSubType from dds::to_msg (3 joints, as the target's arm).
jointd_fuzz(dds_command_fuzz dds_command_fuzz.cpp LIBS jointd_dds_bridge)
