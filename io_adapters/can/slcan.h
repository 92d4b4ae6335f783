#pragma once
// SLCAN (the Lawicel ASCII protocol of USB-CAN dongles such as CANable;
// ../shared/specs/slcan_notes.md): one command per line, ended by CR.
//   tiiiL<dd..>        standard data frame (3 hex id digits, L = '0'..'8')
//   TiiiiiiiiL<dd..>   extended data frame (8 hex id digits, up to 1FFFFFFF)
//   riiiL / RiiiiiiiiL remote frames
//   d/D, b/B           CAN FD frames (b/B: with bit-rate switch), DLC '0'..'F'
//   [ssss]             optional 4-hex-digit timestamp after the data (ignored)
// Replies: CR = OK, BEL (0x07) = error; z / Z acknowledge a transmitted frame.
// Commands (S0-S8 bit rate, O open, L listen-only, C close, V/v/N versions, F flags,
// Z timestamps, M/m acceptance filters) are passed to the owner, which plays either the
// host (sends S, O at start) or the device (answers them).
//
// The parser takes any bytes and never fails: a malformed line (bad hex, an id out of
// range, a length that disagrees with the data, a line longer than any frame) is
// counted and dropped, and parsing goes on at the next CR.

#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "io_adapters/can/can_frame.h"

namespace evtol::can {

// The line for a frame, with its CR. Throws std::invalid_argument for a frame SLCAN
// cannot carry (id out of range, length with no DLC code).
std::string slcan_encode(const CanFrame& f);

struct SlcanCommand {
  std::string text;  // the line without its CR, e.g. "S6", "O", "C", "V"
};
struct SlcanReply {
  enum Kind { kOk, kError, kTransmitted } kind;
};
using SlcanItem = std::variant<CanFrame, SlcanCommand, SlcanReply>;

struct SlcanStats {
  std::uint64_t frames = 0, commands = 0, replies = 0, errors_received = 0, bad_lines = 0, overlong_lines = 0;
};

class SlcanParser {
 public:
  std::vector<SlcanItem> push(std::span<const std::uint8_t> bytes);
  const SlcanStats& stats() const { return stats_; }

 private:
  void line_done(std::vector<SlcanItem>& out);
  std::string line_;
  bool overlong_ = false;
  SlcanStats stats_;
};

// The bit-rate command for a classic CAN bit rate ("S6" for 500000); throws
// std::invalid_argument for a rate SLCAN has no code for.
std::string slcan_bitrate_command(int bitrate);

}  // namespace evtol::can
