#include "config/ini_reader.hpp"

#include <cctype>

namespace jointd::config {

namespace {
bool space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
std::string_view trim(std::string_view s, std::size_t* lead = nullptr) {
  std::size_t a = 0, b = s.size();
  while (a < b && space(s[a])) ++a;
  while (b > a && space(s[b - 1])) --b;
  if (lead) *lead = a;
  return s.substr(a, b - a);
}
// "[name] key" (built by appends: GCC 12's -Wrestrict misfires on chained + here).
std::string where_in(std::string_view name, std::string_view key = {}) {
  std::string s;
  s.reserve(name.size() + key.size() + 3);
  s += '[';
  s.append(name);
  s += ']';
  if (!key.empty()) {
    s += ' ';
    s.append(key);
  }
  return s;
}
}  // namespace

std::string ini_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

const IniEntry* IniSection::find(std::string_view key) const {
  const auto it = by_key.find(ini_lower(key));
  return it == by_key.end() ? nullptr : &entries[it->second];
}

const IniSection* IniFile::find(std::string_view name) const {
  const auto it = by_name.find(ini_lower(name));
  return it == by_name.end() ? nullptr : &sections[it->second];
}

IniFile parse_ini(std::string_view text, Diagnostics& diag) {
  IniFile f;
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte order mark
  IniSection* current = nullptr;
  bool skipping = false;  // inside a section given twice: its entries are not read
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    std::size_t lead = 0;
    const std::string_view line = trim(raw, &lead);
    if (line.empty() || line.front() == ';' || line.front() == '#') continue;
    const std::string where = "line " + std::to_string(line_no);
    if (line.front() == '[') {
      const std::size_t close = line.find(']');
      const std::string_view name =
          close == std::string_view::npos ? std::string_view{} : trim(line.substr(1, close - 1));
      if (close == std::string_view::npos || name.empty() ||
          !trim(line.substr(close + 1)).empty()) {
        diag.add(line_no, static_cast<int>(lead) + 1, where, "a section header [NAME]",
                 std::string(line));
        current = nullptr;
        skipping = true;
        continue;
      }
      const std::string key = ini_lower(name);
      if (const auto it = f.by_name.find(key); it != f.by_name.end()) {
        diag.add(line_no, static_cast<int>(lead) + 1, where_in(name), "each section once",
                 "it again (first at line " + std::to_string(f.sections[it->second].line) + ")");
        current = nullptr;
        skipping = true;
        continue;
      }
      f.by_name.emplace(key, f.sections.size());
      f.sections.push_back(IniSection{std::string(name), line_no, {}, {}});
      current = &f.sections.back();
      skipping = false;
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      diag.add(line_no, static_cast<int>(lead) + 1, where, "KEY=VALUE, [SECTION] or ;comment",
               std::string(line));
      continue;
    }
    if (skipping) continue;
    if (!current) {
      diag.add(line_no, static_cast<int>(lead) + 1, where, "an entry inside a [section]",
               std::string(line));
      continue;
    }
    const std::string_view key = trim(line.substr(0, eq));
    std::size_t value_lead = 0;
    const std::string_view value = trim(line.substr(eq + 1), &value_lead);
    const std::string lower = ini_lower(key);
    if (const auto it = current->by_key.find(lower); it != current->by_key.end()) {
      diag.add(
          line_no, static_cast<int>(lead) + 1, where_in(current->name, key),
          "each key once per section",
          "it again (first at line " + std::to_string(current->entries[it->second].line) + ")");
      continue;
    }
    current->by_key.emplace(lower, current->entries.size());
    current->entries.push_back(IniEntry{std::string(key), std::string(value), line_no,
                                        static_cast<int>(lead + eq + 1 + value_lead) + 1});
  }
  return f;
}

}  // namespace jointd::config
