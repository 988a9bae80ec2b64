#include "config/yaml_node.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "cli/suggest.hpp"

namespace jointd::config {

namespace {

// Strict: the whole scalar must be a number (no trailing text), as std::from_chars reads it.
std::optional<double> parse_double(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (s == ".inf" || s == ".Inf" || s == "+.inf") return std::numeric_limits<double>::infinity();
  if (s == "-.inf" || s == "-.Inf") return -std::numeric_limits<double>::infinity();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string path, Diagnostics* diag)
    : node_(std::move(node)), path_(std::move(path)), diag_(diag) {}

YamlNode YamlNode::missing(std::string path, Diagnostics* diag) {
  YamlNode n(YAML::Node(), std::move(path), diag);
  n.missing_ = true;
  return n;
}

int YamlNode::line() const { return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0; }
int YamlNode::column() const { return node_.Mark().column >= 0 ? node_.Mark().column + 1 : 0; }

void YamlNode::problem(std::string expected, std::string found) const {
  if (missing_ || diag_ == nullptr) return;
  diag_->add(line(), column(), path_, std::move(expected), std::move(found));
}

std::string YamlNode::describe() const {
  if (missing_ || !node_.IsDefined()) return "nothing";
  switch (node_.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "'" + node_.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

double YamlNode::number() const {
  if (missing_) return 0.0;
  if (!node_.IsScalar()) {
    problem("a number", describe());
    return 0.0;
  }
  const std::optional<double> v = parse_double(node_.Scalar());
  if (!v) {
    problem("a number", describe());
    return 0.0;
  }
  if (!std::isfinite(*v)) {
    problem("a finite number", describe());
    return 0.0;
  }
  return *v;
}

double YamlNode::positive() const {
  const double v = number();
  if (!missing_ && v <= 0.0 && node_.IsScalar() && parse_double(node_.Scalar()))
    problem("a positive number", describe());
  return v;
}

double YamlNode::non_negative() const {
  const double v = number();
  if (v < 0.0) problem("a number >= 0", describe());
  return v;
}

double YamlNode::number_in(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi)
    problem("a number in [" + format_number(lo) + ", " + format_number(hi) + "]", describe());
  return v;
}

std::int64_t YamlNode::integer(std::int64_t lo, std::int64_t hi) const {
  if (missing_) return lo;
  std::int64_t v = 0;
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  const char* first = s.data();
  const char* last = s.data() + s.size();
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    first += 2;
    base = 16;
  }
  const auto [end, ec] = std::from_chars(first, last, v, base);
  if (!node_.IsScalar() || s.empty() || ec != std::errc() || end != last) {
    problem("an integer", describe());
    return lo;
  }
  if (v < lo || v > hi) {
    problem("an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", describe());
    return lo;
  }
  return v;
}

bool YamlNode::boolean() const {
  if (missing_) return false;
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
  }
  problem("true or false", describe());
  return false;
}

std::string YamlNode::string() const {
  if (missing_) return {};
  if (!node_.IsScalar()) {
    problem("a string", describe());
    return {};
  }
  return node_.Scalar();
}

std::size_t YamlNode::choice(std::initializer_list<std::string_view> words) const {
  const std::string s = string();
  std::size_t i = 0;
  for (std::string_view w : words) {
    if (s == w) return i;
    ++i;
  }
  if (missing_ || !node_.IsScalar()) return 0;
  std::string expected = "one of";
  for (std::string_view w : words) expected += " '" + std::string(w) + "'";
  expected += cli::did_you_mean(s, std::vector<std::string>(words.begin(), words.end()));
  problem(expected, describe());
  return 0;
}

double YamlNode::angle() const {
  if (missing_) return 0.0;
  if (node_.IsScalar()) {
    std::string s = node_.Scalar();
    const std::size_t deg = s.rfind("deg");
    if (deg != std::string::npos && deg + 3 == s.size()) {
      const std::optional<double> v = parse_double(std::string_view(s).substr(0, deg));
      if (v && std::isfinite(*v)) return *v * M_PI / 180.0;
      problem("an angle (radians, or a number followed by 'deg')", describe());
      return 0.0;
    }
    const std::optional<double> v = parse_double(s);
    if (v && std::isfinite(*v)) return *v;
  }
  problem("an angle (radians, or a number followed by 'deg')", describe());
  return 0.0;
}

std::size_t YamlNode::size() const {
  if (missing_) return 0;
  if (!node_.IsSequence()) {
    problem("a sequence", describe());
    return 0;
  }
  return node_.size();
}

YamlNode YamlNode::element(std::size_t i) const {
  return YamlNode(node_[i], path_ + "[" + std::to_string(i) + "]", diag_);
}

std::vector<YamlNode> YamlNode::elements() const {
  std::vector<YamlNode> out;
  const std::size_t n = size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(element(i));
  return out;
}

std::vector<double> YamlNode::numbers(std::size_t n) const {
  std::vector<double> out;
  if (missing_) return std::vector<double>(n, 0.0);
  if (!node_.IsSequence()) {
    problem(n ? "a sequence of " + std::to_string(n) + " numbers" : "a sequence of numbers",
            describe());
    return std::vector<double>(n, 0.0);
  }
  if (n != 0 && node_.size() != n) {
    problem("a sequence of " + std::to_string(n) + " numbers",
            std::to_string(node_.size()) + " elements");
    return std::vector<double>(n, 0.0);
  }
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(element(i).number());
  return out;
}

std::vector<double> YamlNode::angles(std::size_t n) const {
  std::vector<double> out;
  if (missing_) return std::vector<double>(n, 0.0);
  if (!node_.IsSequence() || (n != 0 && node_.size() != n)) {
    problem(n ? "a sequence of " + std::to_string(n) + " angles" : "a sequence of angles",
            node_.IsSequence() ? std::to_string(node_.size()) + " elements" : describe());
    return std::vector<double>(n, 0.0);
  }
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(element(i).angle());
  return out;
}

MapReader::MapReader(const YamlNode& node) : node_(node) {
  if (node.missing_) return;
  if (!node.node_.IsMap()) {
    node.problem("a map", node.describe());
    return;
  }
  valid_ = true;
  for (const auto& kv : node.node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    const int line = kv.first.Mark().line + 1;
    const int col = kv.first.Mark().column + 1;
    const auto first = std::find_if(entries_.begin(), entries_.end(),
                                    [&](const Entry& e) { return e.key == key; });
    if (first != entries_.end()) {
      if (node.diag_ != nullptr)
        node.diag_->add(line, col, child_path(key), "each key once",
                        "a second '" + key + "' (first on line " + std::to_string(first->line) +
                            ")");
      continue;
    }
    entries_.push_back(Entry{key, kv.second, line, col, false});
  }
}

MapReader::~MapReader() { finish(); }

std::string MapReader::child_path(std::string_view key) const {
  return node_.path_.empty() ? std::string(key) : node_.path_ + "." + std::string(key);
}

bool MapReader::has(std::string_view key) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.key == key; });
}

std::optional<YamlNode> MapReader::optional(std::string_view key) {
  asked_.emplace_back(key);
  for (Entry& e : entries_) {
    if (e.key == key) {
      e.used = true;
      return YamlNode(e.value, child_path(key), node_.diag_);
    }
  }
  return std::nullopt;
}

YamlNode MapReader::required(std::string_view key) {
  std::optional<YamlNode> n = optional(key);
  if (n) return *n;
  if (valid_) node_.problem("a key '" + std::string(key) + "'", "none");
  return YamlNode::missing(child_path(key), node_.diag_);
}

void MapReader::allow(std::string_view key) { (void)optional(key); }

void MapReader::finish() {
  if (finished_) return;
  finished_ = true;
  if (!valid_ || node_.diag_ == nullptr) return;
  for (const Entry& e : entries_) {
    if (e.used) continue;
    const std::string expected = "a known key" + cli::did_you_mean(e.key, asked_);
    node_.diag_->add(e.line, e.column, child_path(e.key), expected,
                     "unknown key '" + e.key + "'");
  }
}

std::optional<YAML::Node> parse_yaml_string(const std::string& text, Diagnostics& diag) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diag.add(e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
             "", "valid YAML", e.msg);
    return std::nullopt;
  }
}

std::optional<YAML::Node> parse_yaml_file(const std::string& file, Diagnostics& diag) {
  std::ifstream in(file);
  if (!in) {
    diag.add(0, 0, "", "a readable file", "cannot open '" + file + "'");
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_yaml_string(ss.str(), diag);
}

}  // namespace jointd::config
