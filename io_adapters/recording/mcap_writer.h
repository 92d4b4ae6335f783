#pragma once
// An MCAP file writer (mcap.dev/spec): header, schemas and channels in the data section as
// they are added, messages in uncompressed chunks with per-channel message indexes, then
// the summary (schemas, channels, statistics, chunk indexes, summary offsets), a footer
// with the summary CRC, and the closing magic. Every CRC the format has is filled in
// (data section, chunks, summary), so readers that check them can.
//
// A file that was never close()d (the recorder was killed) still holds every finished
// chunk; McapReader reads such a file up to its last complete record and says it is
// truncated.

#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "io_adapters/recording/mcap_format.h"

namespace evtol::recording {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class McapWriter {
 public:
  // Creates (or truncates) `path` and writes the magic and the header record. Throws
  // McapError naming the file. `chunk_bytes`: a chunk is closed when it reaches this size.
  McapWriter(const std::string& path, const std::string& profile, const std::string& library,
             std::size_t chunk_bytes = 1 << 20);
  ~McapWriter();  // close()s if still open; errors there are swallowed (call close() to see them)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids start at 1 (0 means "no schema" for a channel).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // Times in nanoseconds (MCAP's convention: log_time since the Unix epoch).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  void close();

  std::uint64_t message_count() const { return message_count_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length, size;
  };
  struct Schema {
    std::uint16_t id;
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t id, schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
  };

  void put(const std::vector<std::uint8_t>& bytes, std::uint32_t* crc);  // crc: runs on over the bytes
  void flush_chunk();
  static void encode(ByteWriter& w, const Schema& s);
  static void encode(ByteWriter& w, const Channel& c);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t chunk_bytes_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;  // mcap_crc32 of the data section so far
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::uint8_t> chunk_;  // the open chunk's records
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // channel -> (log time, offset in chunk)
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::vector<ChunkIndex> chunks_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0, start_ns_ = 0, end_ns_ = 0;
  bool failed_ = false;
};

}  // namespace evtol::recording
