// libFuzzer target: any text as a DBC file (io_adapters/can/dbc.h). It parses or throws
// DbcError, nothing else; every signal of a parsed file encodes and decodes inside its
// message's bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "io_adapters/can/dbc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace evtol::can;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Dbc db = parse_dbc(text, "fuzz.dbc");
    for (const DbcMessage& m : db.messages) {
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.length), 0);
      for (const DbcSignal& s : m.signals) {
        s.encode(s.offset + s.factor, bytes);
        (void)s.decode(bytes);
      }
    }
  } catch (const DbcError&) {
  }
  return 0;
}
