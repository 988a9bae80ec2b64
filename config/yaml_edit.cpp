#include "config/yaml_edit.hpp"

#include <yaml-cpp/yaml.h>

namespace jointd::config {

namespace {

std::string joined(const std::vector<std::string>& path, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n && i < path.size(); ++i) s += (i ? "." : "") + path[i];
  return s;
}

// The end of the value that starts at `pos`: a quoted scalar, a flow collection, or a plain
// scalar up to a comment, the line's end or (inside a flow collection) a separator.
std::size_t value_end(const std::string& t, std::size_t pos, bool in_flow) {
  if (pos >= t.size()) return pos;
  const char c = t[pos];
  if (c == '"' || c == '\'') {
    for (std::size_t i = pos + 1; i < t.size(); ++i) {
      if (c == '"' && t[i] == '\\') {
        ++i;
        continue;
      }
      if (t[i] == c) {
        if (c == '\'' && i + 1 < t.size() && t[i + 1] == '\'') {
          ++i;
          continue;
        }
        return i + 1;
      }
    }
    return t.size();
  }
  if (c == '[' || c == '{') {
    int depth = 0;
    for (std::size_t i = pos; i < t.size(); ++i) {
      if (t[i] == '[' || t[i] == '{') ++depth;
      if (t[i] == ']' || t[i] == '}') {
        if (--depth == 0) return i + 1;
      }
      if (t[i] == '"' || t[i] == '\'') i = value_end(t, i, true) - 1;
    }
    return t.size();
  }
  std::size_t i = pos;
  for (; i < t.size(); ++i) {
    if (t[i] == '\n' || t[i] == '\r') break;
    if (t[i] == '#' && i > pos && (t[i - 1] == ' ' || t[i - 1] == '\t')) break;
    if (in_flow && (t[i] == ',' || t[i] == ']' || t[i] == '}')) break;
  }
  while (i > pos && (t[i - 1] == ' ' || t[i - 1] == '\t')) --i;
  return i;
}

std::size_t line_start(const std::string& t, std::size_t pos) {
  const std::size_t nl = t.rfind('\n', pos == 0 ? 0 : pos - 1);
  return pos == 0 || nl == std::string::npos ? 0 : nl + 1;
}

// The nested block text of path[from..] with the value, indented by `indent`.
std::string block(const std::vector<std::string>& path, std::size_t from, const std::string& value,
                  int indent) {
  std::string s;
  for (std::size_t i = from; i < path.size(); ++i) {
    s += std::string(static_cast<std::size_t>(indent), ' ') + path[i] + ":";
    if (i + 1 == path.size()) {
      s += " " + value + "\n";
    } else {
      s += "\n";
      indent += 2;
    }
  }
  return s;
}

std::string flow(const std::vector<std::string>& path, std::size_t from, const std::string& value) {
  std::string s = path[from] + ": ";
  if (from + 1 == path.size()) return s + value;
  return s + "{" + flow(path, from + 1, value) + "}";
}

// Adds path[from..] to the map `map` (it lacks path[from]).
std::string insert_into(const std::string& t, const YAML::Node& map, const std::vector<std::string>& path,
                        std::size_t from, const std::string& value) {
  const std::size_t start = static_cast<std::size_t>(map.Mark().pos);
  if (map.Style() == YAML::EmitterStyle::Flow) {
    const std::size_t end = value_end(t, start, true);  // just after the closing brace
    if (end == 0 || end > t.size() || t[end - 1] != '}')
      throw std::runtime_error("cannot find the end of the flow map " + joined(path, from));
    std::size_t close = end - 1;
    std::size_t before = close;
    while (before > start && (t[before - 1] == ' ' || t[before - 1] == '\n')) --before;
    const bool empty = t[before - 1] == '{';
    return t.substr(0, before) + (empty ? "" : ", ") + flow(path, from, value) + t.substr(before);
  }
  if (map.size() == 0)
    throw std::runtime_error("cannot add " + joined(path, path.size()) + ": " +
                             joined(path, from) + " is an empty value");
  // A block map: a new line at the first key's indentation, after the map's last content line.
  const int indent = map.Mark().column;
  std::size_t pos = line_start(t, start);
  std::size_t insert_at = std::string::npos;
  bool first = true;
  while (pos < t.size()) {
    std::size_t eol = t.find('\n', pos);
    if (eol == std::string::npos) eol = t.size();
    std::size_t ind = pos;
    while (ind < eol && t[ind] == ' ') ++ind;
    const bool blank = ind == eol || t[ind] == '#';
    if (!blank) {
      if (!first && static_cast<int>(ind - pos) < indent) break;
      insert_at = eol;
    }
    first = false;
    pos = eol + 1;
  }
  if (insert_at == std::string::npos) insert_at = t.size();
  std::string before = t.substr(0, insert_at);
  std::string after = insert_at < t.size() ? t.substr(insert_at) : std::string();
  if (insert_at >= t.size() && !before.empty() && before.back() != '\n') before += '\n';
  else if (insert_at < t.size()) {
    before += '\n';
    after = after.substr(1);  // the newline that ended the last line is now ours
  }
  std::string lines = block(path, from, value, indent);
  if (insert_at < t.size()) {
    return before + lines + after;
  }
  return before + lines;
}

}  // namespace

std::string apply_yaml_edit(const std::string& text, const YamlEdit& edit) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("not YAML: ") + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error("the file is not a YAML map");
  YAML::Node node = root;
  for (std::size_t i = 0; i < edit.path.size(); ++i) {
    const std::string& key = edit.path[i];
    if (key.size() > 7 && key.rfind("[name=", 0) == 0 && key.back() == ']') {
      const std::string name = key.substr(6, key.size() - 7);
      if (!node.IsSequence())
        throw std::runtime_error(joined(edit.path, i) + " is not a sequence");
      YAML::Node found;
      for (const YAML::Node& e : node)
        if (e.IsMap() && e["name"] && e["name"].IsScalar() && e["name"].Scalar() == name) found = e;
      if (!found) throw std::runtime_error("no element named " + name + " in " + joined(edit.path, i));
      node = found;
      continue;
    }
    if (!node.IsMap()) throw std::runtime_error(joined(edit.path, i) + " is not a map");
    const YAML::Node child = node[key];
    if (!child) return insert_into(text, node, edit.path, i, edit.value);
    if (i + 1 == edit.path.size()) {
      if (child.IsSequence() && child.Style() != YAML::EmitterStyle::Flow)
        throw std::runtime_error(joined(edit.path, i + 1) +
                                 " is a block sequence: write it by hand as " + edit.value);
      if (child.IsMap()) throw std::runtime_error(joined(edit.path, i + 1) + " is a map");
      const std::size_t start = static_cast<std::size_t>(child.Mark().pos);
      const std::size_t end = value_end(text, start, node.Style() == YAML::EmitterStyle::Flow);
      return text.substr(0, start) + edit.value + text.substr(end);
    }
    node = child;
  }
  throw std::runtime_error("empty key path");
}

}  // namespace jointd::config
