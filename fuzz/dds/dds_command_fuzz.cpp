// libFuzzer: the bytes of a jointd/command sample as they come off the network (CDR, with the
// 4-byte encapsulation header) -> the generated deserializer -> daemon/dds from_msg. Never a
// crash or an unbounded allocation; a decoded command is either refused with a reason or fully
// within the arm's shape and limits.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "daemon/dds/command_decode.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/dds/safe_type.hpp"
#include "protocol/idl/jointd_msgsPubSubTypes.h"
#include "tests/protocol/test_values.hpp"

namespace {

const jointd::protocol::ControllerInfo& info() {
  static const jointd::protocol::ControllerInfo i = jointd::test::three_joint_info();
  return i;
}

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace jointd;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  dds::SafeType<jointd_msgs::CommandPubSubType> type;  // as the bridge reads it
  jointd_msgs::Command m;
  bool decoded = false;
  try {
    decoded = type.deserialize(&payload, &m);
  } catch (const std::exception&) {
    std::abort();  // escaping the deserializer would end Fast DDS's (or the bridge's) thread
  }
  if (!decoded) return 0;
  const dds::DecodedCommand d = dds::from_msg(m, info());
  if (!d.command) {
    check(!d.reason.empty());
    check(d.refusal.id == m.id());
    check(!d.refusal.accepted());
    return 0;
  }
  const protocol::Command& c = *d.command;
  check(c.id == m.id());
  check(static_cast<std::uint8_t>(c.kind) <=
        static_cast<std::uint8_t>(protocol::CommandKind::kResetFault));
  if (c.kind == protocol::CommandKind::kMoveJoints || c.kind == protocol::CommandKind::kJog) {
    check(c.dofs == 3);
    check(c.speed_scale > 0 && c.speed_scale <= 1);
    for (int j = 0; j < 3; ++j) {
      if (c.kind == protocol::CommandKind::kMoveJoints) {
        check(c.positions[j] >= info().position_min[j] && c.positions[j] <= info().position_max[j]);
        for (int w = 0; w < c.waypoint_count; ++w) check(std::isfinite(c.waypoints[w][j]));
      }
      if (c.has_velocities) check(std::abs(c.velocities[j]) <= info().max_velocity[j]);
    }
    check(c.waypoint_count >= 0 && c.waypoint_count <= protocol::kMaxWaypoints);
  }
  return 0;
}
