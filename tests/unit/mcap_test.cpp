// MCAP writer and reader (io_adapters/recording). The files are also read by @mcap/core,
// an independent implementation, in tests/integration/record_replay_test.cpp.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include "io_adapters/recording/mcap_format.h"
#include "io_adapters/recording/mcap_reader.h"
#include "io_adapters/recording/mcap_writer.h"

namespace evtol::recording {
namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("evtol_mcap_" + std::to_string(getpid()) + "_" + name)).string();
}

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A file with two channels, small chunks so it has several, and messages of every size 0..N.
std::string write_sample(const std::string& name, std::size_t chunk_bytes = 256) {
  const std::string path = temp_file(name);
  McapWriter w(path, "", "test", chunk_bytes);
  const auto s = w.add_schema("pkg::msg::A", "omgidl", "struct A { double x; };");
  const auto a = w.add_channel(s, "rt/a", "cdr", {{"k", "v"}, {"dds_type", "pkg::msg::dds_::A_"}});
  const auto b = w.add_channel(0, "rt/b", "application/octet-stream");
  for (std::uint32_t i = 0; i < 40; ++i) {
    std::vector<std::uint8_t> data(i, static_cast<std::uint8_t>(i));
    w.write(i % 3 == 0 ? b : a, i, 1000 + 10ull * i, 500 + i, data.data(), data.size());
  }
  w.close();
  return path;
}

TEST(Crc32, CheckValueOfTheIeeeCrc) {
  // The CRC catalogue's check value for CRC-32/ISO-HDLC, the CRC MCAP uses: zlib's crc32()
  // and our running form of it, in one go and in pieces (an empty piece changes nothing).
  const std::string s = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(::crc32(0, p, static_cast<uInt>(s.size())), 0xCBF43926u);
  EXPECT_EQ(mcap_crc32(0, p, s.size()), 0xCBF43926u);
  EXPECT_EQ(mcap_crc32(mcap_crc32(mcap_crc32(0, p, 4), nullptr, 0), p + 4, 5), 0xCBF43926u);
  EXPECT_EQ(mcap_crc32(0, nullptr, 0), 0u);
}

TEST(Mcap, WhatIsWrittenReadsBackInOrderAcrossChunks) {
  const std::string path = write_sample("roundtrip");
  const McapContents c = read_mcap(path);
  EXPECT_TRUE(c.complete);
  EXPECT_EQ(c.library, "test");
  ASSERT_EQ(c.schemas.size(), 1u);
  EXPECT_EQ(c.schemas.at(1).name, "pkg::msg::A");
  EXPECT_EQ(c.schemas.at(1).data, "struct A { double x; };");
  ASSERT_EQ(c.channels.size(), 2u);
  EXPECT_EQ(c.channels.at(1).metadata.at("dds_type"), "pkg::msg::dds_::A_");
  EXPECT_EQ(c.channels.at(2).schema_id, 0);
  ASSERT_NE(c.channel("rt/b"), nullptr);
  ASSERT_EQ(c.messages.size(), 40u);
  for (std::uint32_t i = 0; i < 40; ++i) {
    const McapMessage& m = c.messages[i];
    EXPECT_EQ(m.sequence, i);
    EXPECT_EQ(m.channel_id, i % 3 == 0 ? 2 : 1);
    EXPECT_EQ(m.log_time_ns, 1000 + 10ull * i);
    EXPECT_EQ(m.publish_time_ns, 500 + i);
    EXPECT_EQ(m.data, std::vector<std::uint8_t>(i, static_cast<std::uint8_t>(i)));
  }
  // It ends with the magic, as it starts.
  const auto bytes = slurp(path);
  ASSERT_GT(bytes.size(), 16u);
  EXPECT_TRUE(std::equal(bytes.end() - 8, bytes.end(), std::begin(kMcapMagic)));
  std::remove(path.c_str());
}

TEST(Mcap, ACutFileReadsUpToItsLastWholeRecordAtEveryLength) {
  const std::string path = write_sample("cut");
  const auto bytes = slurp(path);
  std::remove(path.c_str());
  std::size_t previous = 0;
  for (std::size_t n = 8; n < bytes.size(); ++n) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    McapContents c;
    ASSERT_NO_THROW(c = parse_mcap(cut, "cut")) << n;
    EXPECT_FALSE(c.complete) << n;
    EXPECT_GE(c.messages.size(), previous) << n;  // more bytes never give fewer messages
    previous = c.messages.size();
  }
  EXPECT_EQ(previous, 40u);  // the summary is all that the last cut lost
  // Where it stopped is said (evtol_replay reports it).
  const std::vector<std::uint8_t> half(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2));
  EXPECT_NE(parse_mcap(half, "cut").stopped.find("runs past the end of the file"), std::string::npos);
}

// Issue 21: the magic followed by garbage was read as an empty recording ("no channel for topic
// rt/evtol/actuators"); it is corrupt at byte 8, and said so.
TEST(Mcap, TheMagicThenGarbageIsCorruptAtByte8) {
  std::vector<std::uint8_t> b = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  for (int i = 0; i < 300; ++i) b.push_back(static_cast<std::uint8_t>(i * 37 + 11));
  try {
    parse_mcap(b, "g.mcap");
    FAIL();
  } catch (const McapError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("g.mcap: byte 8: a record (opcode 11) of ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated or corrupt"), std::string::npos) << e.what();
  }
}

TEST(Mcap, DamageIsReportedWithFileAndByte) {
  const std::string path = write_sample("damage", 1 << 20);
  auto bytes = slurp(path);
  std::remove(path.c_str());
  {
    auto b = bytes;
    b[0] = 'X';
    try {
      parse_mcap(b, "f.mcap");
      FAIL();
    } catch (const McapError& e) {
      EXPECT_NE(std::string(e.what()).find("f.mcap: byte 0: not an MCAP file"), std::string::npos) << e.what();
    }
  }
  // The one chunk: flip a byte of its records.
  const McapContents ok = parse_mcap(bytes, "ok");
  std::size_t chunk = 8;
  while (bytes[chunk] != static_cast<std::uint8_t>(McapOp::kChunk)) {
    std::uint64_t len = 0;
    for (int k = 0; k < 8; ++k) len |= static_cast<std::uint64_t>(bytes[chunk + 1 + k]) << (8 * k);
    chunk += 9 + len;
  }
  {
    auto b = bytes;
    b[chunk + 9 + 8 + 8 + 8 + 4 + 4 + 8 + 30] ^= 0x40;
    try {
      parse_mcap(b, "f.mcap");
      FAIL();
    } catch (const McapError& e) {
      EXPECT_NE(std::string(e.what()).find("chunk CRC mismatch"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("f.mcap: byte "), std::string::npos) << e.what();
    }
  }
  {
    // A compression we do not read: said, not guessed at.
    auto b = bytes;
    const std::size_t comp = chunk + 9 + 8 + 8 + 8 + 4;
    ASSERT_EQ(b[comp], 0);
    b.insert(b.begin() + static_cast<std::ptrdiff_t>(comp) + 4, {'z', 's', 't', 'd'});
    b[comp] = 4;
    std::uint64_t len = 0;
    for (int k = 0; k < 8; ++k) len |= static_cast<std::uint64_t>(b[chunk + 1 + k]) << (8 * k);
    len += 4;
    for (int k = 0; k < 8; ++k) b[chunk + 1 + k] = static_cast<std::uint8_t>(len >> (8 * k));
    try {
      parse_mcap(b, "f.mcap");
      FAIL();
    } catch (const McapError& e) {
      EXPECT_NE(std::string(e.what()).find("compressed with 'zstd'"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(ok.messages.size(), 40u);
}

TEST(Mcap, WriterRefusesWhatTheFormatCannotSay) {
  EXPECT_THROW(McapWriter("/nonexistent_dir/x.mcap", "", "test"), McapError);
  const std::string path = temp_file("refuse");
  McapWriter w(path, "", "test");
  EXPECT_THROW(w.add_channel(7, "rt/x", "cdr"), McapError);  // no schema 7
  EXPECT_THROW(w.write(3, 0, 0, 0, nullptr, 0), McapError);  // no channel 3
  w.close();
  EXPECT_THROW(w.write(1, 0, 0, 0, nullptr, 0), McapError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace evtol::recording
