#include "tools/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace jointd::tools {

namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes
constexpr std::size_t kChunkBytes = 1 << 20;  // a chunk is closed past 1 MiB of records

enum Op : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05,
  kChunk = 0x06, kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B,
  kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};

// Little-endian fields as the specification lays them out.
struct Fields {
  std::string b;
  Fields& u8(std::uint8_t v) { b.push_back(static_cast<char>(v)); return *this; }
  template <class T>
  Fields& le(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    return *this;
  }
  Fields& u16(std::uint16_t v) { return le(v); }
  Fields& u32(std::uint32_t v) { return le(v); }
  Fields& u64(std::uint64_t v) { return le(v); }
  Fields& str(std::string_view s) { u32(static_cast<std::uint32_t>(s.size())); b.append(s); return *this; }
  Fields& raw(std::string_view s) { b.append(s); return *this; }
};

std::string record(Op op, const Fields& f) {
  Fields r;
  r.u8(op).u64(f.b.size()).raw(f.b);
  return r.b;
}

}  // namespace

McapWriter::McapWriter(const std::string& path, std::string_view profile)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot create the file (" + std::strerror(errno) + ")");
  out_.write(kMagic, 8);
  offset_ = 8;
  put(record(kHeader, Fields{}.str(profile).str("jointd jointctl record")));
}

McapWriter::~McapWriter() {
  if (!finished_) {
    try {
      finish();
    } catch (...) {
    }
  }
}

void McapWriter::put(const std::string& r) {
  out_.write(r.data(), static_cast<std::streamsize>(r.size()));
  offset_ += r.size();
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 means "no schema"
  schemas_.push_back(record(kSchema, Fields{}.u16(id).str(name).str(encoding).str(data)));
  put(schemas_.back());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema, std::string_view topic,
                                      std::string_view message_encoding) {
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channels_.push_back(
      record(kChannel, Fields{}.u16(id).u16(schema).str(topic).str(message_encoding).u32(0)));
  put(channels_.back());
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t t, std::string_view data) {
  if (chunk_.records.empty()) chunk_.start = t;
  chunk_.start = std::min(chunk_.start, t);
  chunk_.end = std::max(chunk_.end, t);
  chunk_.index[channel].emplace_back(t, chunk_.records.size());
  chunk_.records += record(kMessage,
                           Fields{}.u16(channel).u32(sequence_[channel]++).u64(t).u64(t).raw(data));
  if (messages_ == 0) first_time_ = t;
  first_time_ = std::min(first_time_, t);
  last_time_ = std::max(last_time_, t);
  ++messages_;
  ++channel_counts_[channel];
  if (chunk_.records.size() >= kChunkBytes) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.records.empty()) return;
  ChunkIndex ci;
  ci.start = chunk_.start;
  ci.end = chunk_.end;
  ci.offset = offset_;
  ci.size = chunk_.records.size();
  Fields f;
  f.u64(chunk_.start).u64(chunk_.end).u64(ci.size).u32(0).str("").u64(ci.size).raw(chunk_.records);
  const std::string c = record(kChunk, f);
  ci.length = c.size();
  put(c);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_.index) {
    Fields m;
    m.u16(channel).u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, o] : entries) m.u64(t).u64(o);
    ci.index_offsets[channel] = offset_;
    put(record(kMessageIndex, m));
  }
  ci.index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(ci);
  chunk_ = Chunk{};
}

void McapWriter::finish() {
  if (finished_) return;
  finished_ = true;
  flush_chunk();
  put(record(kDataEnd, Fields{}.u32(0)));
  const std::uint64_t summary_start = offset_;
  struct Group {
    Op op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](Op op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const std::string& r : records) put(r);
    groups.push_back({op, start, offset_ - start});
  };
  group(kSchema, schemas_);
  group(kChannel, channels_);
  Fields s;
  s.u64(messages_).u16(static_cast<std::uint16_t>(schemas_.size()))
      .u32(static_cast<std::uint32_t>(channels_.size())).u32(0).u32(0)
      .u32(static_cast<std::uint32_t>(chunk_indexes_.size())).u64(first_time_).u64(last_time_)
      .u32(static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [channel, n] : channel_counts_) s.u16(channel).u64(n);
  group(kStatistics, {record(kStatistics, s)});
  std::vector<std::string> indexes;
  for (const ChunkIndex& ci : chunk_indexes_) {
    Fields f;
    f.u64(ci.start).u64(ci.end).u64(ci.offset).u64(ci.length)
        .u32(static_cast<std::uint32_t>(ci.index_offsets.size() * 10));
    for (const auto& [channel, o] : ci.index_offsets) f.u16(channel).u64(o);
    f.u64(ci.index_length).str("").u64(ci.size).u64(ci.size);
    indexes.push_back(record(kChunkIndex, f));
  }
  group(kChunkIndex, indexes);
  const std::uint64_t offsets_start = offset_;
  for (const Group& g : groups)
    put(record(kSummaryOffset, Fields{}.u8(g.op).u64(g.start).u64(g.length)));
  put(record(kFooter, Fields{}.u64(summary_start).u64(offsets_start).u32(0)));
  out_.write(kMagic, 8);
  out_.close();
  if (!out_) throw std::runtime_error(path_ + ": write failed (" + std::strerror(errno) + ")");
}

}  // namespace jointd::tools
