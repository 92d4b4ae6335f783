// libFuzzer target: any bytes into the MCAP reader (io_adapters/recording/mcap_reader.h). It
// returns what it could read or throws McapError; nothing else (no crash, no other
// exception, no read outside the input).
#include <cstdint>
#include <vector>

#include "io_adapters/recording/mcap_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  try {
    const auto c = evtol::recording::parse_mcap(bytes, "fuzz");
    for (const auto& m : c.messages) {
      if (!c.channels.count(m.channel_id)) __builtin_trap();  // a message only on a defined channel
    }
  } catch (const evtol::recording::McapError&) {
  }
  return 0;
}
