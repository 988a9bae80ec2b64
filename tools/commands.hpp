// The jointctl subcommands.
//
// To add a subcommand `foo`:
//   1. write tools/foo_command.cpp defining
//        int run_foo(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err)
//      (read options with args, call args.finish(), then usually
//      `return run_jsonl(in, out, handler);` for a JSON Lines calculator);
//   2. add its declaration below (one line);
//   3. add its row to kCommands in tools/commands.cpp (one line);
//   4. add foo_command.cpp to the jointctl sources, and the library it needs to the jointctl
//      libraries, in tools/CMakeLists.txt (one line each).
// Return 0 if every line succeeded, 1 if some failed; throw cli::UsageError or config::ConfigError for
// a bad command line or config file (jointctl prints the message and exits with status 2).
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

#include "cli/args.hpp"

namespace jointd::tools {

using CommandFn = int (*)(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);

struct Command {
  std::string_view name;     // "fk"
  std::string_view summary;  // one line for `jointctl --help`
  CommandFn run;
  // Optional: the usage line and option list shown by `jointctl <name> --help`.
  std::string_view help = {};
};

int run_version(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_transmission(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_fk(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_ik(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_jacobian(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_dynamics(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_plan(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
// Gains from the book's models (tune_command.cpp, controller_config/servo_gains.hpp).
int run_tune(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_canopen(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
// `canopen eds` (eds_command.cpp), dispatched by run_canopen.
int run_canopen_eds(cli::Args& args, std::ostream& out, std::ostream& err);
// The commissioning walk-through on a live bus (commission_command.cpp).
int run_commission(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
// DDS clients of a running jointd (docs/dds.md): status_command.cpp, events_command.cpp,
// motion_commands.cpp.
int run_status(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_events(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_list(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_param(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_enable(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_disable(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_stop(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_quick_stop(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_reset_fault(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_home(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_move(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_move_linear(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_move_circular(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_jog(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
// The per-cycle recorder (record_command.cpp) and its plot (plot_command.cpp).
int run_record(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_plot(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);
// The step test (step_command.cpp): a step on one joint, recorded, measured, beside the model.
int run_step(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err);

// All commands, in the order `jointctl --help` lists them.
std::span<const Command> commands();
// The command called `name`, or nullptr.
const Command* find_command(std::string_view name);

}  // namespace jointd::tools
