// "Did you mean ...?" for misspelt option and key names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace jointd::cli {

// The candidate closest to word by edit distance, if close enough to be a likely typo
// (distance <= max(1, length/3)); empty if none is.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

// The candidates as a sentence lists them: "a, b, c" ("" for none).
std::string listed(const std::vector<std::string>& candidates);

}  // namespace jointd::cli
