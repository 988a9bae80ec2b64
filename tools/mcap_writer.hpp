// A minimal MCAP writer (https://mcap.dev/spec, major version 0): one file, JSON-schema channels,
// uncompressed chunks with message indexes, and a summary section (schemas, channels,
// statistics, chunk indexes) so that indexed readers (Foxglove Studio, PlotJuggler, the mcap
// CLI, @mcap/core's McapIndexedReader) open it without a linear scan. CRCs are written as 0,
// which the specification defines as "not computed".
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace jointd::tools {

class McapWriter {
 public:
  // Opens `path` and writes the magic and header; throws std::runtime_error naming the file.
  McapWriter(const std::string& path, std::string_view profile);
  ~McapWriter();  // finish() if not done (errors then swallowed)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  std::uint16_t add_schema(std::string_view name, std::string_view encoding,
                           std::string_view data);
  std::uint16_t add_channel(std::uint16_t schema, std::string_view topic,
                            std::string_view message_encoding);
  void write(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data);
  // The last chunk, the data end, the summary and the footer; throws on a write error.
  void finish();

 private:
  struct Chunk {
    std::string records;
    std::uint64_t start = 0, end = 0;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  };
  struct ChunkIndex {
    std::uint64_t start = 0, end = 0, offset = 0, length = 0, index_length = 0, size = 0;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void flush_chunk();
  void put(const std::string& record);  // to the file, counting the offset

  std::string path_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;
  bool finished_ = false;
  std::vector<std::string> schemas_, channels_;  // their records, again for the summary
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t messages_ = 0, first_time_ = 0, last_time_ = 0;
  Chunk chunk_;
  std::vector<ChunkIndex> chunk_indexes_;
};

}  // namespace jointd::tools
