#include "cli/joint_option.hpp"

#include <charconv>

#include "cli/args.hpp"
#include "cli/suggest.hpp"

namespace jointd::cli {

int joint_index(std::string_view option, std::string_view text,
                const std::vector<std::string>& names) {
  const int n = static_cast<int>(names.size());
  int number = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (ec == std::errc() && end == text.data() + text.size() && number >= 1 && number <= n)
    return number - 1;
  for (int j = 0; j < n; ++j)
    if (names[static_cast<std::size_t>(j)] == text) return j;
  throw UsageError(std::string(option) + ": expected a joint number 1.." + std::to_string(n) +
                   " or a joint's name (" + listed(names) + "), got '" + std::string(text) + "'" +
                   did_you_mean(text, names));
}

}  // namespace jointd::cli
