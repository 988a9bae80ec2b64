// What Fast DDS has in /dev/shm (its shared-memory transport's and data-sharing's files, all
// named fast*): jointd shares no memory, so a test can ask that nothing new appeared.
#pragma once

#include <dirent.h>

#include <set>
#include <string>
#include <string_view>

namespace jointd::test {

inline std::set<std::string> fast_dds_shm_entries() {
  std::set<std::string> names;
  if (DIR* d = opendir("/dev/shm")) {
    while (dirent* e = readdir(d))
      if (std::string_view(e->d_name).starts_with("fast")) names.insert(e->d_name);
    closedir(d);
  }
  return names;
}

// Fast DDS's files there now that were not in `before`.
inline std::set<std::string> added_since(const std::set<std::string>& before) {
  std::set<std::string> added;
  for (const std::string& n : fast_dds_shm_entries())
    if (!before.count(n)) added.insert(n);
  return added;
}

}  // namespace jointd::test
