#include "tools/commands.hpp"

namespace jointd::tools {

namespace {
// One row per subcommand (see commands.hpp for how to add one).
constexpr Command kCommands[] = {
    {"version", "print the jointd version", run_version, "usage: jointctl version\n"},
    {"fk", "forward kinematics: joint angles -> tool pose", run_fk,
     "usage: jointctl fk --robot FILE|NAME [--all-frames]\n"
     "  {\"q\": [...]} -> {\"pose\": 4x4 tool frame in base, \"frames\"?: 4x4 of frames 1..n}\n"},
    {"ik", "inverse kinematics: tool pose -> every joint solution", run_ik,
     "usage: jointctl ik --robot FILE|NAME\n"
     "  {\"pose\": 4x4, \"q_seed\"?: [...], \"flags\"?: {\"arm\": 1|-1, \"elbow\": 1|-1, "
     "\"wrist\": 1|-1}}\n"
     "  -> {\"solutions\": [{\"q\", \"flags\"}], \"method\", \"reason\"? (when there is none)}\n"
     "  closed form for PUMA-560-type and YG-1-type chains (nearest to q_seed first), otherwise\n"
     "  damped least squares from q_seed\n"},
    {"jacobian", "geometric Jacobian at the tool point (rows v then w)", run_jacobian,
     "usage: jointctl jacobian --robot FILE|NAME [--frame base|tool]\n"
     "  {\"q\": [...]} -> {\"jacobian\": 6 x n}\n"},
    {"dynamics", "inverse dynamics: q, qd, qdd (, wrench) -> joint torques", run_dynamics,
     "usage: jointctl dynamics --robot FILE|NAME [--terms]\n"
     "  {\"q\", \"qd\"?, \"qdd\"?, \"wrench\"?: [fx, fy, fz, mx, my, mz]} -> {\"tau\"}\n"
     "  qd and qdd default to zero: {\"q\": [...]} alone gives the torques that hold the arm "
     "still\n"
     "  with --terms also \"mass_matrix\", \"gravity\", \"coriolis\" (and \"balancer\")\n"
     "  wrench: exerted by the tool on its surroundings, world frame, moment about the tool "
     "point\n"},
    {"plan", "jerk-limited time-optimal trajectory between joint states", run_plan,
     "usage: jointctl plan [--sample DT]\n"
     "  {\"current_position\", \"current_velocity\", \"current_acceleration\", "
     "\"target_position\",\n"
     "   \"target_velocity\", \"target_acceleration\", \"max_velocity\", \"max_acceleration\",\n"
     "   \"max_jerk\", \"min_velocity\"?, \"min_acceleration\"?, \"synchronization\"?: "
     "time|phase|none}\n"
     "  -> {\"result\": \"ok\", \"duration\", \"samples\"? (with --sample:\n"
     "      [{\"t\", \"position\", \"velocity\", \"acceleration\", \"jerk\"}])}\n"
     "  a line the planner refuses: {\"error\": \"line N: the planner refused: joint J: why\",\n"
     "      \"result\": error name, \"joint\": J (from 1)}; exit status 1 if any line failed\n"},
    {"canopen", "CAN bus commissioning: scan nodes, SDO read/write, live frame monitor, EDS import",
     run_canopen,
     "usage: jointctl canopen scan --bus URI [--nodes 1-5,9] [--timeout S] [--listen S] "
     "[--passive]\n"
     "       jointctl canopen sdo read NODE INDEX[:SUB] --bus URI [--type T]\n"
     "       jointctl canopen sdo write NODE INDEX[:SUB] VALUE --type T --bus URI\n"
     "       jointctl canopen monitor --bus URI [--duration S] [--count N]\n"
     "  each also takes --trace FILE.pcap (or FILE.log for candump) and --json\n"
     "  URI: socketcan://can0, udp://127.0.0.1:15001?local=15000, loopback://NAME; add tap=1\n"
     "       (udp://...?local=15000&tap=1) to listen read-only to a bus another process holds\n"
     "  INDEX is hex, always: 4 digits (1018, 607A) or 0x and 1-4 digits (0x1018); SUB is\n"
     "       decimal or 0x hex (4, 0x04); a decimal-looking index of another length is refused\n"
     "  T: u8 u16 u32 i8 i16 i32 string hex; scan reads 0x1000, 0x1008, 0x1018 of every node\n"
     "  a bus jointd holds: monitor and scan listen as a read-only tap of its traffic (scan is\n"
     "       then passive: nodes by heartbeat and the frames they send, no identity); sdo is\n"
     "       refused (it must send); --passive listens only on any bus (e.g. can0 under jointd)\n"
     "  exit status: 0 ok, 1 no node answered / SDO failed / bus unavailable, 2 usage error\n"
     "       jointctl canopen eds FILE.eds [--name NAME] [--node N] [--mode csp|csv|cst]\n"
     "  prints the drive entry for the robot file's canopen: buses: drives: from a vendor's EDS\n"
     "  (CiA 306): device_type, identity, mode, scaling, PDO maps of PDO-mappable objects, and\n"
     "  as comments what else the EDS says (default maps, option codes, PLACEHOLDER values)\n"
     "  exit status: 0 ok, 1 jointd cannot run the drive as described (PROBLEM lines),\n"
     "  2 usage error or a bad EDS (file:line)\n"},
    {"commission", "compare the drives on a live bus with the robot file (SDO reads only)",
     run_commission,
     "usage: jointctl commission --robot FILE [--bus URI] [--timeout S] [--nodes 1-5,9] [--json]\n"
     "  scans the bus, reads each drive's identity (0x1018), device type (0x1000), supported\n"
     "  modes (0x6502) and scaling objects (0x608F, 0x6091, 0x6092, 0x6076, 0x6072, 0x607D,\n"
     "  0x605A, 0x6085, ...), compares them with the file's canopen: drive entries, and prints\n"
     "  the differences and the suggested YAML. Reads only: nothing moves, no NMT, no writes.\n"
     "  --bus overrides the bus of a single-bus file\n"
     "  exit status: 0 the drives match the file, 1 differences (or a drive missing), 2 usage\n"
     "  or config error\n"},
    {"status", "a running jointd's status over DDS, one JSON object per snapshot", run_status,
     "usage: jointctl status [--watch] [--count K] [--dds-domain N] [--dds-profile FILE]\n"
     "                       [--timeout S]\n"
     "  prints one status snapshot (K with --count; all until stopped with --watch) as JSON:\n"
     "  state, motion, fault as names; joints and motors with their names; loop statistics\n"
     "  exit status: 0 ok, 2 usage error or no jointd answered within the timeout (default 3 s)\n"
     "  every DDS command also takes --controller NAME (the controller to talk to, see\n"
     "  `jointctl list`; without it the only one answering, refused if several answer) and\n"
     "  --security DIR (the identity to act with; default $JOINTD_SECURITY)\n"},
    {"list", "the controllers answering on the DDS domain", run_list,
     "usage: jointctl list [--dds-domain N] [--dds-profile FILE] [--security DIR] [--timeout S]\n"
     "  one JSON object per jointd: {\"name\", \"robot\", \"host\", \"pid\", \"security\"}\n"
     "  exit status: 0 one or more answered, 2 usage error or none within the timeout\n"},
    {"param", "a running jointd's live parameters: list, get, set between two cycles, save",
     run_param,
     "usage: jointctl param list | get NAME | set NAME VALUE | save FILE [--from ORIGINAL]\n"
     "                     [--controller NAME] [--dds-domain N] [--security DIR] [--timeout S]\n"
     "  NAME: the robot file's key path: controller.pid.<drive>.<Pgain|Igain|Dgain|FF0|FF1|FF2|\n"
     "  bias|deadband|maxerror|maxerrorI|maxerrorD|maxcmdD|maxcmdDD|maxoutput>,\n"
     "  controller.feedforward, controller.speed_override, safety.following_error.<joint>,\n"
     "  safety.min_following_error.<joint>, joints.<joint>.limits.<velocity|acceleration|jerk>\n"
     "  list / get: one JSON object per parameter {\"name\", \"value\", \"unit\", "
     "\"at_rest_only\"}\n"
     "  set: VALUE as written in the file; checked as the file is (same sentences), applied\n"
     "  between two cycles, an event; limits and following errors only at rest; prints the ack\n"
     "  save: the robot file jointd started with (or --from ORIGINAL) with the values now,\n"
     "  comments and layout kept; one JSON line per change, then {\"saved\", \"changed\"}\n"
     "  exit status: 0 ok, 1 refused / unknown / not written, 2 usage error or no answer\n"},
    {"events", "a running jointd's events (the last 100, then new ones with --follow)", run_events,
     "usage: jointctl events [--follow] [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"
     "  one JSON object per event: {\"stamp_ns\", \"kind\", \"text\", ...}\n"},
    {"enable", "enable the drives (inactive -> active, holding where the arm is)", run_enable,
     "usage: jointctl enable [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"
     "                       [--controller NAME] [--security DIR]\n"
     "  prints the ack: {\"id\", \"accepted\", \"code\", \"reason\"}; a command the permissions\n"
     "  refuse: {\"accepted\": false, \"code\": \"not_permitted\", \"error\": ...}, exit 1\n"
     "  exit status: 0 accepted, 1 refused, 2 usage error or no answer within the timeout\n"},
    {"disable", "disable the drives (a jerk-limited stop first if moving)", run_disable,
     "usage: jointctl disable [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"},
    {"stop", "jerk-limited stop, stay active", run_stop,
     "usage: jointctl stop [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"},
    {"quick-stop", "the drives' quick stop (a fault state: reset-fault to go on)", run_quick_stop,
     "usage: jointctl quick-stop [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"},
    {"reset-fault", "clear a fault whose cause is gone (fault -> inactive)", run_reset_fault,
     "usage: jointctl reset-fault [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"},
    {"home", "home the drives with incremental encoders (CiA 402 homing mode), in order", run_home,
     "usage: jointctl home [--wait] [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"
     "  while active and at rest; with --wait also waits until every joint is referenced (or a\n"
     "  fault); moves are refused before (\"joint 2 (shoulder) not homed\")\n"},
    {"move", "move the joints to target positions (jerk-limited, through waypoints)", run_move,
     "usage: jointctl move --positions q1,q2,... [--speed-scale S] [--sync time|phase|none]\n"
     "                     [--waypoint q1,q2,...]... [--wait] [--dds-domain N] [--timeout S]\n"
     "  radians (metres for prismatic joints); prints the ack as JSON; with --wait also waits\n"
     "  for the motion to finish (or a fault) and prints {\"id\", \"finished\", \"positions\"}\n"
     "  exit status: 0 accepted (and finished), 1 refused or fault, 2 usage error / no answer\n"},
    {"move-linear", "move the tool point on a straight line to a pose (docs/cartesian.md)",
     run_move_linear,
     "usage: jointctl move-linear --xyz X,Y,Z [--rpy R,P,Y] [--frame base|tool] [--speed-scale S] "
     "[--speed V]\n"
     "                            [--acceleration A] [--jerk J] [--trapezoid] [--blend R]\n"
     "                            [--wait] [--dds-domain N] [--timeout S]\n"
     "  metres and radians in the base frame; rpy as in ROS / URDF (R = Rz(Y) Ry(P) Rx(R)),\n"
     "  the orientation at the start kept when --rpy is left out, slerped otherwise. --frame\n"
     "  tool: X,Y,Z and R,P,Y in the tool's frame at the start instead. --speed (m/s),\n"
     "  --acceleration, --jerk: at most the robot file's tool: limits: (their default); every "
     "joint's own\n"
     "  limits hold along the whole path too. Refused before motion, with the point and why:\n"
     "  out of reach, a singularity, a joint limit, a branch change. Sent while a move runs,\n"
     "  it starts from that one's end; with that one's --blend R (m) it is blended in R before\n"
     "  its end without stopping (the ack's value: the zone taken). Output and exit as move.\n"},
    {"move-circular", "move the tool point on an arc (through a via point, or about a centre)",
     run_move_circular,
     "usage: jointctl move-circular (--via X,Y,Z --xyz X,Y,Z | --centre X,Y,Z --angle A\n"
     "                              [--axis X,Y,Z]) [--rpy R,P,Y] [--follow-path] [--speed V]\n"
     "                              [--acceleration A] [--jerk J] [--trapezoid] [--wait] ...\n"
     "  from the current pose through --via to --xyz, or about --centre by --angle radians\n"
     "  (right-handed about --axis, default 0,0,1); the orientation slerps to --rpy (kept\n"
     "  without it) or, with --follow-path, turns with the arc. Otherwise as move-linear.\n"},
    {"jog", "jog the joints or the tool until Ctrl-C or --duration, then stop", run_jog,
     "usage: jointctl jog (--velocities v1,v2,... | --cartesian vx,vy,vz[,wx,wy,wz]\n"
     "                    [--frame base|tool]) [--speed-scale S] [--renew-period S]\n"
     "                    [--duration S] [--dds-domain N] [--timeout S]\n"
     "  --velocities: joint velocities (rad/s, m/s). --cartesian: the tool point's velocity\n"
     "  (m/s) and angular velocity about it (rad/s), in the base frame or the tool's (turning\n"
     "  with it); within tool: limits: of the robot file, slowed where a joint would pass its\n"
     "  limits (near a singularity), braking joint by joint before a joint's range ends.\n"
     "  Sends the jog, renews it every --renew-period (default 0.05 s; the controller ends a\n"
     "  jog not renewed within 0.2 s), and on Ctrl-C (SIGINT / SIGTERM) or after --duration S\n"
     "  sends stop. Prints the jog's ack, any refused renewal, and the stop's ack.\n"
     "  Exit: 0 stop accepted, 1 the jog, a renewal or the stop refused, 2 no answer.\n"},
    {"record", "every control cycle's samples into a CSV or MCAP file (lossless)", run_record,
     "usage: jointctl record --output FILE.csv|FILE.mcap [--duration S] [--until finished|fault]\n"
     "                       [--trigger 'SIGNAL>VALUE' [--pre S]] [--signals LIST]\n"
     "                       [--dds-domain N] [--dds-profile FILE] [--timeout S]\n"
     "  One row (CSV) or JSON message on /jointd/record (MCAP) per cycle: time (s), cycle, state,\n"
     "  motion and the signals: per joint position, velocity, setpoint_position,\n"
     "  setpoint_velocity, setpoint_acceleration, following_error, effort; per motor\n"
     "  motor_position, motor_position_command, motor_torque, motor_torque_command, statusword;\n"
     "  latency, exec (us). --signals picks kinds or NAME.KIND (j2.following_error).\n"
     "  Stops after --duration S, when the move finishes (--until finished) or at a fault\n"
     "  (--until fault), or on Ctrl-C. --trigger starts the recording when a signal crosses a\n"
     "  value (abs(SIGNAL) for its magnitude), with --pre S seconds from before it; time 0 is\n"
     "  the trigger. Prints a summary: samples, first/last cycle, gaps, missing_cycles.\n"
     "  exit status: 0 every cycle recorded, 1 cycles missing (said) or the trigger never\n"
     "  fired, 2 usage error or no jointd answered\n"},
    {"plot", "draw a record CSV: setpoint vs actual, following error, effort per joint", run_plot,
     "usage: jointctl plot FILE.csv [--output OUT.png|OUT.svg] [--joints j1,j2]\n"
     "  matplotlib (python3-matplotlib) draws one row per joint on a shared time axis;\n"
     "  a panels CSV (\"# TITLE\", time, columns PANEL|UNIT|LABEL; the rig's examples) one\n"
     "  panel per PANEL. Default output FILE.png. JOINTD_PYTHON names another python3.\n"
     "  exit status: 0 drawn, 1 drawing failed, 2 usage error, bad file or no matplotlib\n"},
    {"step", "a step on one joint: rise, overshoot, settling, period, omega0/xi vs the model",
     run_step,
     "usage: jointctl step --joint J --amplitude A [--mode position|velocity] [--duration S]\n"
     "                     [--output FILE.csv|FILE.mcap] [--robot FILE|NAME] [--json]\n"
     "                     [--controller NAME] [--dds-domain N] [--timeout S]\n"
     "  On an enabled arm at rest: the controller steps joint J's setpoint (J: its number from\n"
     "  1, or its name) by A (rad or m; with --mode velocity its velocity setpoint by A per s,\n"
     "  held --duration, then a jerk-limited stop) past the planner, every supervision on. A\n"
     "  is at most half the joint's following-error limit at rest (velocity: half its velocity\n"
     "  limit); where the step ends must be inside the limits. The recorder's samples over\n"
     "  --duration S (default 2, velocity 0.5) give rise time (10-90 %), overshoot, settling\n"
     "  time (2 %), steady-state error, the period and the omega0/xi they imply, printed beside\n"
     "  what the axis' model predicts at this pose (DC: omega0 (4-24), xi (4-25); hydraulic:\n"
     "  (4-37) from omega_h, zeta_h, K_v) from --robot (default: the file jointd runs, else the\n"
     "  shipped robot of the controller's name). --output keeps the record; --json prints one\n"
     "  object instead of the table.\n"
     "  exit status: 0 measured, 1 refused (the reason printed), faulted or too short,\n"
     "  2 usage error or no jointd answered\n"},
    {"tune", "gains from the book's models: each axis' loop now and for a wanted omega0/xi",
     run_tune,
     "usage: jointctl tune --robot FILE|NAME [--omega W] [--zeta Z] [--joint J]\n"
     "  Prints one JSON object per axis (or joint J: its number from 1, or its name): what the\n"
     "  models say of its loop now (the table jointd --check-config prints) and the gains for\n"
     "  the wanted loop.\n"
     "  DC axes: omega0 = sqrt(K/J), xi = C/(2 sqrt(JK)) (4-24, 4-25), kept at most half the\n"
     "  lowest mechanical mode (default: that) and xi at least the motor's own (default 0.7);\n"
     "  proposes Pgain/Dgain (N.m/rad, N.m.s/rad at the motor: cst) or kp/kd (V/rad: the\n"
     "  book's voltage loop, drives.plants position_loop).\n"
     "  Hydraulic axes: --omega is the velocity gain K_v (1/s), kept at most half the limit\n"
     "  2 zeta_h w_h of (4-37) (default: that); proposes Pgain (valve command per metre).\n"
     "  A wanted loop outside the limits: an \"error\" beside the proposal at the limit, exit "
     "1.\n"},
    {"transmission", "motor angles <-> joint angles through the robot's drive train",
     run_transmission,
     "usage: jointctl transmission --robot FILE|NAME [--limits | --units]\n"
     "  JSON Lines in, one object per line:\n"
     "    {\"motor\": [...], \"motor_velocity\"?, \"motor_acceleration\"?, \"joint_effort\"?}\n"
     "      -> {\"joint\", \"joint_velocity\"?, \"joint_acceleration\"?, \"motor_effort\"?, "
     "\"jacobian\"}\n"
     "    {\"joint\": [...], \"joint_velocity\"?, \"joint_acceleration\"?, \"motor_effort\"?}\n"
     "      -> {\"motor\", \"motor_velocity\"?, \"motor_acceleration\"?, \"joint_effort\"?, "
     "\"jacobian\"}\n"
     "  jacobian = dq/dphi (rows joints, columns motors); SI units, radians.\n"
     "  --robot  a robot YAML with a 'transmission:' section, or puma560, yg1, arcwelder5\n"
     "  --limits print the limits across the transmission (motor ranges, what the joint limits\n"
     "           demand of each motor, joint limits the motors guarantee) and exit\n"
     "  --units  print, per joint, which way its motor turns for +q, drive counts per joint\n"
     "           unit and the rated torque at the joint (the file's canopen: drives; the\n"
     "           table jointd --check-config prints) and exit\n"},
};
}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

const Command* find_command(std::string_view name) {
  for (const Command& c : kCommands) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace jointd::tools
