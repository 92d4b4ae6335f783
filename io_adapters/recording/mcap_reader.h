#pragma once
// Reads a whole MCAP file (mcap.dev/spec) as the recorder writes it, or as other writers
// do with uncompressed chunks: schemas, channels and every message in file order. Checks
// the magic, every record's bounds, the chunk CRCs and the data-section CRC where they are
// non-zero. A file that ends early (a recorder that was killed) is read up to its last
// whole record and reported as not complete; anything else malformed throws McapError
// naming the file, the byte offset and what was expected there.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "io_adapters/recording/mcap_writer.h"

namespace evtol::recording {

struct McapSchema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

struct McapChannel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0, publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

struct McapContents {
  std::string profile, library;
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, McapChannel> channels;
  std::vector<McapMessage> messages;  // file order (within a chunk, record order)
  bool complete = false;              // the data section ended with DataEnd and the file with the magic
  // Where reading stopped before DataEnd, and why ("byte 1234: a record of 99 bytes runs past the
  // end of the file, 12 left"): a recording cut off by its recorder's end, or corrupt bytes.
  // Everything before it was read; empty when the data section ended properly.
  std::string stopped;

  // The channel of a topic, or nullptr.
  const McapChannel* channel(const std::string& topic) const;
};

McapContents read_mcap(const std::string& path);
// The same from bytes in memory (`name` names them in errors).
McapContents parse_mcap(const std::vector<std::uint8_t>& bytes, const std::string& name);

}  // namespace evtol::recording
