# The command line of jointd, jointctl and jointsim (one option parser) and the one "did you mean"
# (options, subcommands, JSON and YAML keys): included by tools/, config/, daemon/ and rig/. And
# SIGINT / SIGTERM as a request to stop (interrupt.hpp: jointd, jointctl jog, monitor, record).
jointd_library(jointd_cli args.cpp suggest.cpp interrupt.cpp joint_option.cpp)
