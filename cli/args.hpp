// Command-line options of one jointctl subcommand, read on demand by the command itself.
//
// The command asks for what it accepts, then calls finish(), which rejects anything it did not
// ask for (with a "did you mean" hint), so a typo never silently falls back to a default:
//   const bool terms = args.flag("--terms");
//   const std::string robot = args.required_option("--robot");
//   const double dt = args.number_option("--sample", 0.0);
//   args.finish();
// Options take their value as "--robot FILE" or "--robot=FILE"; giving one twice is an error.
// "--" ends the options: later words are positional even if they start with '-'.
// Ask for positional() after all flags and options, since until an option is asked for its value
// cannot be told from a positional word.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jointd::cli {

// A command-line mistake: jointctl prints the message and exits with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // The words after the subcommand name.
  explicit Args(std::vector<std::string> words);
  Args(int argc, const char* const* argv);  // argc words starting at argv[0]

  // True if the flag is present. UsageError if given twice or given a value ("--terms=1").
  bool flag(std::string_view name);
  // The option's value if present. UsageError if given twice or without a value.
  std::optional<std::string> option(std::string_view name);
  // Every value of an option that may be repeated ("--waypoint A --waypoint B"), in order.
  std::vector<std::string> repeated_option(std::string_view name);
  // As option(), but UsageError if absent.
  std::string required_option(std::string_view name);
  // A finite number (default_value if absent). UsageError if the value is not a number.
  double number_option(std::string_view name, double default_value);
  // The i-th positional word (0-based), if present.
  std::optional<std::string> positional(std::size_t i);

  // "--help" or "-h" before any "--".
  bool wants_help() const;

  // UsageError for the first word no flag/option/positional call consumed.
  void finish();

  const std::vector<std::string>& words() const { return words_; }

 private:
  // Indices of words naming `name` ("name" or "name=value") before the end of options.
  std::vector<std::size_t> occurrences(std::string_view name) const;
  void remember(std::string_view name);

  std::vector<std::string> words_;
  std::vector<bool> taken_;         // consumed by a flag, an option (name or value), or is the "--"
  std::vector<bool> asked_;         // returned by positional()
  std::size_t end_of_options_;      // index of "--", or words_.size()
  std::vector<std::string> known_;  // names asked for, for "did you mean"
};

}  // namespace jointd::cli
