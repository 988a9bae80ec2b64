// Two test benches made by scripts/security-init.sh, once per test process: `a` (the one jointd
// runs with: a/jointd, a/operator, a/observer) and `b` (another CA, same roles). Removed at exit.
#pragma once

#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/subprocess.hpp"

namespace jointd::test {

struct TestPki {
  std::string root, a, b;
  std::string error;  // why it could not be made (the tests then fail with it)

  static const TestPki& get() {
    static TestPki pki = make();
    return pki;
  }

 private:
  static TestPki make() {
    TestPki p;
    char tmpl[] = "/tmp/jointd-pki-XXXXXX";
    if (mkdtemp(tmpl) == nullptr) {
      p.error = "mkdtemp failed";
      return p;
    }
    p.root = tmpl;
    p.a = p.root + "/a";
    p.b = p.root + "/b";
    for (const std::string& d : {p.a, p.b}) {
      const RunResult r = run_program(
          {"/bin/bash", std::string(JOINTD_SOURCE_DIR) + "/scripts/security-init.sh", d}, 60);
      if (r.exit_code != 0) p.error += "security-init.sh " + d + ": " + r.err;
    }
    static const std::string root = p.root;
    std::atexit([] { std::filesystem::remove_all(root); });
    return p;
  }
};

}  // namespace jointd::test
