// jointctl canopen eds FILE.eds: a vendor's Electronic Data Sheet -> the drive entry for the
// robot file's canopen: section (config/eds_drive_entry.hpp), printed as the loader reads it.
#include <iostream>
#include <string>

#include "config/canopen_writer.hpp"
#include "config/eds_drive_entry.hpp"
#include "config/eds_loader.hpp"
#include "cli/args.hpp"
#include "tools/commands.hpp"

namespace jointd::tools {

int run_canopen_eds(cli::Args& args, std::ostream& out, std::ostream& err) {
  config::EdsEntryOptions o;
  if (auto name = args.option("--name")) {
    if (name->empty() || name->find_first_of(" :#{}[],") != std::string::npos)
      throw cli::UsageError("--name '" + *name + "' must be a plain word (the joint or motor name)");
    o.name = *name;
  }
  if (auto node = args.option("--node")) {
    std::size_t used = 0;
    long v = -1;
    try {
      v = std::stol(*node, &used, 0);
    } catch (...) {
    }
    if (used != node->size() || v < 1 || v > 127)
      throw cli::UsageError("--node '" + *node + "' must be a node id 1..127");
    o.node = static_cast<std::uint8_t>(v);
  }
  if (auto mode = args.option("--mode")) {
    if (*mode == "csp")
      o.mode = cia402::Mode::kCyclicPosition;
    else if (*mode == "csv")
      o.mode = cia402::Mode::kCyclicVelocity;
    else if (*mode == "cst")
      o.mode = cia402::Mode::kCyclicTorque;
    else
      throw cli::UsageError("--mode '" + *mode + "' is not one of csp csv cst");
  }
  const auto file = args.positional(1);
  if (!file) throw cli::UsageError("usage: jointctl canopen eds FILE.eds [--name NAME] [--node N]");
  args.finish();
  const config::Eds eds = config::load_eds(*file);  // ConfigError: exit 2 with file:line
  const config::EdsDriveEntry e = config::drive_entry_from_eds(eds, o);
  std::vector<std::string> comments = e.comments;
  for (const std::string& p : e.problems) comments.push_back("PROBLEM: " + p);
  out << "# canopen: buses: - drives: entry\n";
  config::write_drive_entry(out, e.node, e.drive, 0, comments);
  for (const std::string& p : e.problems) err << "canopen eds: " << p << "\n";
  return e.problems.empty() ? 0 : 1;
}

}  // namespace jointd::tools
