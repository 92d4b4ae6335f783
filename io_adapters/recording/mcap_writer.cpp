#include "io_adapters/recording/mcap_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include "io_adapters/recording/mcap_format.h"

namespace evtol::recording {

McapWriter::McapWriter(const std::string& path, const std::string& profile, const std::string& library,
                       std::size_t chunk_bytes)
    : path_(path), chunk_bytes_(chunk_bytes) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw McapError(path + ": cannot create: " + std::strerror(errno));
  std::vector<std::uint8_t> b(std::begin(kMcapMagic), std::end(kMcapMagic));
  ByteWriter w(b);
  const std::size_t at = w.begin_record(McapOp::kHeader);
  w.str(profile);
  w.str(library);
  w.end_record(at);
  put(b, &data_crc_);
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const McapError&) {
  }
}

void McapWriter::put(const std::vector<std::uint8_t>& bytes, std::uint32_t* crc) {
  if (!file_) throw McapError(path_ + ": written after close");
  if (bytes.empty()) return;
  if (failed_) throw McapError(path_ + ": an earlier write failed; nothing more is written");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    failed_ = true;  // the file's offsets are no longer known: close() only closes it
    throw McapError(path_ + ": write failed at byte " + std::to_string(offset_) + ": " + std::strerror(errno));
  }
  if (crc) *crc = mcap_crc32(*crc, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

void McapWriter::encode(ByteWriter& w, const Schema& s) {
  const std::size_t at = w.begin_record(McapOp::kSchema);
  w.u16(s.id);
  w.str(s.name);
  w.str(s.encoding);
  w.str(s.data);  // bytes: the same uint32 length prefix
  w.end_record(at);
}

void McapWriter::encode(ByteWriter& w, const Channel& c) {
  const std::size_t at = w.begin_record(McapOp::kChannel);
  w.u16(c.id);
  w.u16(c.schema_id);
  w.str(c.topic);
  w.str(c.encoding);
  const std::size_t m = w.begin_prefixed();
  for (const auto& [k, v] : c.metadata) {
    w.str(k);
    w.str(v);
  }
  w.end_prefixed(m);
  w.end_record(at);
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max() - 1) throw McapError(path_ + ": too many schemas");
  schemas_.push_back({static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data});
  std::vector<std::uint8_t> b;
  ByteWriter w(b);
  encode(w, schemas_.back());
  put(b, &data_crc_);
  return schemas_.back().id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) throw McapError(path_ + ": channel '" + topic + "' names unknown schema " +
                                                   std::to_string(schema_id));
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max() - 1) throw McapError(path_ + ": too many channels");
  channels_.push_back({static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata});
  std::vector<std::uint8_t> b;
  ByteWriter w(b);
  encode(w, channels_.back());
  put(b, &data_crc_);
  return channels_.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  if (!file_) throw McapError(path_ + ": written after close");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw McapError(path_ + ": message on unknown channel " + std::to_string(channel_id));
  }
  if (chunk_.empty()) {
    chunk_start_ns_ = log_time_ns;
    chunk_end_ns_ = log_time_ns;
  }
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  ByteWriter w(chunk_);
  const std::size_t at = w.begin_record(McapOp::kMessage);
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time_ns);
  w.u64(publish_time_ns);
  w.raw(data, size);
  w.end_record(at);
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  if (message_count_ == 0) start_ns_ = end_ns_ = log_time_ns;
  start_ns_ = std::min(start_ns_, log_time_ns);
  end_ns_ = std::max(end_ns_, log_time_ns);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

// Chunk record, then one MessageIndex record per channel in it (spec: "Message Index
// records follow the chunk they index").
void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex ci{chunk_start_ns_, chunk_end_ns_, offset_, 0, {}, 0, chunk_.size()};
  std::vector<std::uint8_t> b;
  ByteWriter w(b);
  const std::size_t at = w.begin_record(McapOp::kChunk);
  w.u64(chunk_start_ns_);
  w.u64(chunk_end_ns_);
  w.u64(chunk_.size());                          // uncompressed size
  w.u32(mcap_crc32(0, chunk_.data(), chunk_.size()));  // uncompressed CRC
  w.str("");                                     // no compression
  w.u64(chunk_.size());
  w.raw(chunk_.data(), chunk_.size());
  w.end_record(at);
  ci.length = b.size();
  const std::size_t index_start = b.size();
  for (const auto& [channel, entries] : chunk_index_) {
    ci.index_offsets[channel] = offset_ + b.size();
    const std::size_t r = w.begin_record(McapOp::kMessageIndex);
    w.u16(channel);
    const std::size_t p = w.begin_prefixed();
    for (const auto& [t, off] : entries) {
      w.u64(t);
      w.u64(off);
    }
    w.end_prefixed(p);
    w.end_record(r);
  }
  ci.index_length = b.size() - index_start;
  put(b, &data_crc_);
  chunks_.push_back(ci);
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::close() {
  if (!file_) return;
  if (failed_) {
    std::fclose(file_);
    file_ = nullptr;
    throw McapError(path_ + ": not finished (a write failed); its complete chunks are readable");
  }
  flush_chunk();
  {
    std::vector<std::uint8_t> b;
    ByteWriter w(b);
    const std::size_t at = w.begin_record(McapOp::kDataEnd);
    w.u32(data_crc_);
    w.end_record(at);
    put(b, nullptr);
  }
  // Summary: one group per record kind, each located by a SummaryOffset record.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  struct Group {
    McapOp op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](McapOp op, const std::vector<std::uint8_t>& bytes) {
    if (bytes.empty()) return;
    groups.push_back({op, offset_, bytes.size()});
    put(bytes, &summary_crc);
  };
  {
    std::vector<std::uint8_t> b;
    ByteWriter w(b);
    for (const auto& s : schemas_) encode(w, s);
    group(McapOp::kSchema, b);
  }
  {
    std::vector<std::uint8_t> b;
    ByteWriter w(b);
    for (const auto& c : channels_) encode(w, c);
    group(McapOp::kChannel, b);
  }
  {
    std::vector<std::uint8_t> b;
    ByteWriter w(b);
    const std::size_t at = w.begin_record(McapOp::kStatistics);
    w.u64(message_count_);
    w.u16(static_cast<std::uint16_t>(schemas_.size()));
    w.u32(static_cast<std::uint32_t>(channels_.size()));
    w.u32(0);  // attachments
    w.u32(0);  // metadata
    w.u32(static_cast<std::uint32_t>(chunks_.size()));
    w.u64(start_ns_);
    w.u64(end_ns_);
    const std::size_t m = w.begin_prefixed();
    for (const auto& [channel, n] : channel_counts_) {
      w.u16(channel);
      w.u64(n);
    }
    w.end_prefixed(m);
    w.end_record(at);
    group(McapOp::kStatistics, b);
  }
  {
    std::vector<std::uint8_t> b;
    ByteWriter w(b);
    for (const auto& ci : chunks_) {
      const std::size_t at = w.begin_record(McapOp::kChunkIndex);
      w.u64(ci.start_ns);
      w.u64(ci.end_ns);
      w.u64(ci.offset);
      w.u64(ci.length);
      const std::size_t m = w.begin_prefixed();
      for (const auto& [channel, off] : ci.index_offsets) {
        w.u16(channel);
        w.u64(off);
      }
      w.end_prefixed(m);
      w.u64(ci.index_length);
      w.str("");
      w.u64(ci.size);  // compressed size = uncompressed: no compression
      w.u64(ci.size);
      w.end_record(at);
    }
    group(McapOp::kChunkIndex, b);
  }
  const std::uint64_t summary_offset_start = offset_;
  {
    std::vector<std::uint8_t> b;
    ByteWriter w(b);
    for (const auto& g : groups) {
      const std::size_t at = w.begin_record(McapOp::kSummaryOffset);
      w.u8(static_cast<std::uint8_t>(g.op));
      w.u64(g.start);
      w.u64(g.length);
      w.end_record(at);
    }
    put(b, &summary_crc);
  }
  {
    // The summary CRC runs through the footer's summary_offset_start field.
    std::vector<std::uint8_t> b;
    ByteWriter w(b);
    w.u8(static_cast<std::uint8_t>(McapOp::kFooter));
    w.u64(8 + 8 + 4);
    w.u64(summary_start);
    w.u64(summary_offset_start);
    summary_crc = mcap_crc32(summary_crc, b.data(), b.size());
    w.u32(summary_crc);
    w.raw(kMcapMagic, sizeof kMcapMagic);
    put(b, nullptr);
  }
  const bool ok = std::fflush(file_) == 0;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) throw McapError(path_ + ": could not flush the file: " + std::strerror(errno));
}

}  // namespace evtol::recording
