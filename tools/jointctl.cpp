// jointctl: the operator CLI. `jointctl <command> [options]`; the commands are in commands.cpp.
// Exit status (interfaces.md): 0 all lines ok, 1 some line failed, 2 usage or config error.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "config/diagnostics.hpp"
#include "cli/args.hpp"
#include "tools/commands.hpp"
#include "cli/suggest.hpp"

namespace {

using jointd::tools::Command;

constexpr int kUsageExit = 2;

void print_usage(std::ostream& os) {
  os << "usage: jointctl <command> [options]\n"
        "       jointctl <command> --help   (or: jointctl help <command>)\n\n"
        "Offline calculators read one JSON object per line on stdin and write one per line on\n"
        "stdout. Exit status: 0 all lines ok, 1 some line failed, 2 usage or config error.\n\n"
        "commands:\n";
  std::size_t width = 0;
  for (const Command& c : jointd::tools::commands()) width = std::max(width, c.name.size());
  for (const Command& c : jointd::tools::commands()) {
    os << "  " << c.name << std::string(width - c.name.size() + 2, ' ') << c.summary << '\n';
  }
}

void print_command_help(const Command& c, std::ostream& os) {
  if (c.help.empty()) {
    os << "usage: jointctl " << c.name << " [options]\n";
  } else {
    os << c.help;
    if (!c.help.ends_with('\n')) os << '\n';
  }
  os << '\n' << c.summary << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  if (argc < 2) {
    print_usage(std::cerr);
    return kUsageExit;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || (name == "help" && argc == 2)) {
    print_usage(std::cout);
    return 0;
  }
  // "jointctl help fk" = "jointctl fk --help".
  const bool help_for = name == "help";
  const std::string command_name = help_for ? argv[2] : name;
  if (name == "--version") {
    jointd::cli::Args none(std::vector<std::string>{});
    return jointd::tools::run_version(none, std::cin, std::cout, std::cerr);
  }
  const Command* command = jointd::tools::find_command(command_name);
  if (command == nullptr) {
    std::vector<std::string> names;
    for (const Command& c : jointd::tools::commands()) names.emplace_back(c.name);
    std::cerr << "jointctl: unknown command '" << command_name << "'"
              << jointd::cli::did_you_mean(command_name, names) << "\n\n";
    print_usage(std::cerr);
    return kUsageExit;
  }
  jointd::cli::Args args(argc - 2, argv + 2);
  if (help_for || args.wants_help()) {
    print_command_help(*command, std::cout);
    return 0;
  }
  try {
    return command->run(args, std::cin, std::cout, std::cerr);
  } catch (const jointd::cli::UsageError& e) {
    std::cerr << "jointctl " << name << ": " << e.what() << "\n(see 'jointctl " << name
              << " --help')\n";
    return kUsageExit;
  } catch (const jointd::config::ConfigError& e) {
    std::cerr << "jointctl " << name << ": config error:\n" << e.what() << '\n';
    return kUsageExit;
  } catch (const std::exception& e) {
    // Anything else escaping a command happened before or outside the line protocol.
    std::cerr << "jointctl " << name << ": error: " << e.what() << '\n';
    return kUsageExit;
  }
}
