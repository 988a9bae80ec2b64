// The generated type supports catch only fastcdr's NotEnoughMemoryException while deserializing;
// anything else a peer can put in a payload (an unknown encapsulation kind: BadParamException)
// would escape DataReader::take_next_sample and end the thread that called it. Every type jointd
// and jointctl READ goes through this wrapper: a sample that cannot be decoded is dropped.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

namespace jointd::dds {

template <class Generated>
class SafeType final : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (...) {
      return false;
    }
  }
};

}  // namespace jointd::dds
