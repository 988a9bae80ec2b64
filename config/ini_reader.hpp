// A small INI reader for CiA 306 Electronic Data Sheets: `[section]` headers, `key=value`
// lines, `;` comment lines. Section and key names compare case-insensitively (CiA 306 says so);
// values are kept as written, trimmed. Every entry keeps its line, so what reads it later can
// name file:line. Written here rather than taken from Debian's libinih: that build calls its
// handler without line numbers (INI_HANDLER_LINENO 0) and cuts lines at 200 characters.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "config/diagnostics.hpp"

namespace jointd::config {

struct IniEntry {
  std::string key;    // as written
  std::string value;  // trimmed
  int line = 0;
  int value_column = 0;  // 1-based column of the value's first character
};

struct IniSection {
  std::string name;  // as written
  int line = 0;
  std::vector<IniEntry> entries;
  // The entry called `key` (any case), or nullptr.
  const IniEntry* find(std::string_view key) const;

  std::unordered_map<std::string, std::size_t> by_key;  // lower-case key -> entries index
};

struct IniFile {
  std::vector<IniSection> sections;
  // The section called `name` (any case), or nullptr.
  const IniSection* find(std::string_view name) const;

  std::unordered_map<std::string, std::size_t> by_name;  // lower-case name -> sections index
};

std::string ini_lower(std::string_view s);

// Problems (a line that is neither header, entry nor comment; an entry before any section; a
// section or key given twice) are added to diag; the rest of the file is still read.
IniFile parse_ini(std::string_view text, Diagnostics& diag);

}  // namespace jointd::config
