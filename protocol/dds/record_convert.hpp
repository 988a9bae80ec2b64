// jointd/record samples (protocol/idl/jointd_record.idl) to and from the recorder's struct
// (protocol/record_sample.hpp). Pure functions.
#pragma once

#include "protocol/idl/jointd_record.h"
#include "protocol/record_sample.hpp"

namespace jointd::dds {

// Appends s to the batch (the caller keeps it within the IDL's bound of 32).
void append(const protocol::RecordSample& s, jointd_msgs::RecordBatch& batch);
// A received sample; joints and motors beyond kMaxJoints are ignored.
protocol::RecordSample from_msg(const jointd_msgs::RecordSample& m);

inline constexpr std::size_t kRecordBatchMax = 32;  // the IDL's bound

}  // namespace jointd::dds
