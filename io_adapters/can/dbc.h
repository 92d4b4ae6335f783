#pragma once
// DBC files (the CAN database format of Vector's tools, read by canmatrix and cantools;
// ../shared/specs/dbc_canmatrix_notes.md): the messages (BO_), their signals (SG_: start
// bit, length, byte order @1 Intel / @0 Motorola, sign, factor, offset, min, max, unit,
// receivers), the nodes (BU_), and each message's cycle time from the GenMsgCycleTime
// attribute (BA_ "GenMsgCycleTime" BO_ <id> <ms>;).
//
// Read strictly: an unknown statement, a malformed BO_ or SG_, a signal outside its
// message's bytes or overlapping another, duplicate ids or names, multiplexed signals and
// float signals (SIG_VALTYPE_; not supported) are errors naming the file and line.
// Comments (CM_), value tables (VAL_, VAL_TABLE_), attribute definitions and the other
// statements of the format are read and ignored.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace evtol::can {

class DbcError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DbcSignal {
  std::string name;
  int start_bit = 0, length = 0;
  bool little_endian = true, is_signed = false;
  double factor = 1.0, offset = 0.0, min = 0.0, max = 0.0;
  std::string unit;
  std::vector<std::string> receivers;
  int line = 0;

  // physical = raw * factor + offset.
  double decode(std::span<const std::uint8_t> data) const;
  // Writes the raw value nearest to `physical` (saturated to the raw range; returns
  // false when it had to saturate).
  bool encode(double physical, std::span<std::uint8_t> data) const;
  std::uint64_t raw(std::span<const std::uint8_t> data) const;
};

struct DbcMessage {
  std::uint32_t id = 0;  // without the extended flag
  bool extended = false;
  std::string name, transmitter;
  int length = 0;          // bytes
  int cycle_time_ms = 0;   // 0: not cyclic
  std::vector<DbcSignal> signals;
  int line = 0;
  const DbcSignal* signal(const std::string& name) const;
};

struct Dbc {
  std::string file;
  std::vector<std::string> nodes;
  std::vector<DbcMessage> messages;
  const DbcMessage* message(std::uint32_t id, bool extended) const;
  const DbcMessage* message(const std::string& name) const;
};

Dbc parse_dbc(const std::string& text, const std::string& file_name);
Dbc load_dbc(const std::string& path);  // DbcError names the file if it cannot be read

}  // namespace evtol::can
