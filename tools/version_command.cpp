// jointctl version: the project version CMake was configured with (project(jointd VERSION ...)).
#include <ostream>

#include "tools/commands.hpp"

#ifndef JOINTD_VERSION
#error "JOINTD_VERSION must be defined by the build (tools/CMakeLists.txt)"
#endif

namespace jointd::tools {

int run_version(cli::Args& args, std::istream& /*in*/, std::ostream& out, std::ostream& /*err*/) {
  args.finish();
  out << "jointd " << JOINTD_VERSION << '\n';
  return 0;
}

}  // namespace jointd::tools
