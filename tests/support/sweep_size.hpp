// The size of a randomized sweep, enlarged by hand through an environment variable
// (JOINTD_PLANNER_SWEEP, JOINTD_ARM_SEEDS): unset gives the default; anything but a positive
// whole number fails the calling test, since a sweep of zero cases would pass checking nothing.
#pragma once

#include <gtest/gtest.h>

#include <cerrno>
#include <climits>
#include <cstdlib>

namespace jointd::test {

inline int sweep_size(const char* variable, int default_size) {
  const char* env = std::getenv(variable);
  if (env == nullptr) return default_size;
  errno = 0;
  char* end = nullptr;
  const long n = std::strtol(env, &end, 10);
  if (end == env || *end != '\0' || errno != 0 || n <= 0 || n > INT_MAX) {
    ADD_FAILURE() << variable << "=\"" << env << "\": not a positive whole number of cases";
    return 0;
  }
  return static_cast<int>(n);
}

}  // namespace jointd::test
