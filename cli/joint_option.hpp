// A joint named on the command line (--joint J): its number from 1, or its name in the robot
// file, as jointctl step and tune take it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace jointd::cli {

// The index (from 0) of the joint `text` names among `names`; throws UsageError naming the
// option, what it takes and the nearest name.
int joint_index(std::string_view option, std::string_view text,
                const std::vector<std::string>& names);

}  // namespace jointd::cli
