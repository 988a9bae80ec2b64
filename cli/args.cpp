#include "cli/args.hpp"

#include <charconv>
#include <cmath>

#include "cli/suggest.hpp"

namespace jointd::cli {

namespace {
// "-x", "--name"; but "-" (stdin) and negative numbers ("-0.5") are plain words.
bool is_option_word(std::string_view w) {
  return w.size() > 1 && w[0] == '-' && !(w[1] >= '0' && w[1] <= '9') && w[1] != '.';
}
}  // namespace

Args::Args(std::vector<std::string> words)
    : words_(std::move(words)), taken_(words_.size()), asked_(words_.size()) {
  end_of_options_ = words_.size();
  for (std::size_t i = 0; i < words_.size(); ++i) {
    if (words_[i] == "--") {
      end_of_options_ = i;
      taken_[i] = true;
      break;
    }
  }
}

Args::Args(int argc, const char* const* argv)
    : Args(std::vector<std::string>(argv, argv + (argc > 0 ? argc : 0))) {}

void Args::remember(std::string_view name) {
  for (const std::string& k : known_) {
    if (k == name) return;
  }
  known_.emplace_back(name);
}

std::vector<std::size_t> Args::occurrences(std::string_view name) const {
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < end_of_options_; ++i) {
    const std::string_view w = words_[i];
    if (w == name || (w.size() > name.size() && w.starts_with(name) && w[name.size()] == '=')) {
      at.push_back(i);
    }
  }
  return at;
}

bool Args::flag(std::string_view name) {
  remember(name);
  const std::vector<std::size_t> at = occurrences(name);
  for (std::size_t i : at) {
    if (words_[i] != name) throw UsageError(std::string(name) + " takes no value");
  }
  if (at.size() > 1) throw UsageError(std::string(name) + " given more than once");
  for (std::size_t i : at) taken_[i] = true;
  return !at.empty();
}

std::optional<std::string> Args::option(std::string_view name) {
  remember(name);
  const std::vector<std::size_t> at = occurrences(name);
  if (at.empty()) return std::nullopt;
  if (at.size() > 1) throw UsageError(std::string(name) + " given more than once");
  const std::size_t i = at.front();
  taken_[i] = true;
  if (words_[i] != name) return words_[i].substr(name.size() + 1);  // "--name=value"
  if (i + 1 >= end_of_options_ || taken_[i + 1] || is_option_word(words_[i + 1])) {
    std::string msg = std::string(name) + " needs a value";
    if (i + 1 < end_of_options_) msg += ", found '" + words_[i + 1] + "'";
    throw UsageError(msg);
  }
  taken_[i + 1] = true;
  return words_[i + 1];
}

std::vector<std::string> Args::repeated_option(std::string_view name) {
  remember(name);
  std::vector<std::string> values;
  for (std::size_t i : occurrences(name)) {
    taken_[i] = true;
    if (words_[i] != name) {
      values.push_back(words_[i].substr(name.size() + 1));
      continue;
    }
    if (i + 1 >= end_of_options_ || taken_[i + 1] || is_option_word(words_[i + 1]))
      throw UsageError(std::string(name) + " needs a value");
    taken_[i + 1] = true;
    values.push_back(words_[i + 1]);
  }
  return values;
}

std::string Args::required_option(std::string_view name) {
  std::optional<std::string> v = option(name);
  if (!v) throw UsageError("missing " + std::string(name) + " (required)");
  return *v;
}

double Args::number_option(std::string_view name, double default_value) {
  const std::optional<std::string> v = option(name);
  if (!v) return default_value;
  std::string_view s = *v;
  if (s.starts_with('+')) s.remove_prefix(1);
  double d = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(d)) {
    throw UsageError(std::string(name) + ": expected a finite number, found '" + *v + "'");
  }
  return d;
}

std::optional<std::string> Args::positional(std::size_t i) {
  std::size_t seen = 0;
  for (std::size_t k = 0; k < words_.size(); ++k) {
    if (taken_[k]) continue;  // a flag, an option or its value, or the "--"
    if (k < end_of_options_ && is_option_word(words_[k])) continue;
    if (seen == i) {
      asked_[k] = true;
      return words_[k];
    }
    ++seen;
  }
  return std::nullopt;
}

bool Args::wants_help() const {
  for (std::size_t i = 0; i < end_of_options_; ++i) {
    if (words_[i] == "--help" || words_[i] == "-h") return true;
  }
  return false;
}

void Args::finish() {
  for (std::size_t i = 0; i < words_.size(); ++i) {
    if (taken_[i] || asked_[i]) continue;
    const std::string& w = words_[i];
    if (i < end_of_options_ && is_option_word(w)) {
      const std::string name = w.substr(0, w.find('='));
      throw UsageError("unknown option '" + name + "'" + did_you_mean(name, known_));
    }
    throw UsageError("unexpected argument '" + w + "'");
  }
}

}  // namespace jointd::cli
