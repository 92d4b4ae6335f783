// libFuzzer target: any bytes into the SLCAN line parser (io_adapters/can/slcan.h). Every
// frame it returns must encode to a line that parses back to the same frame.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <variant>

#include "io_adapters/can/slcan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace evtol::can;
  SlcanParser p;
  for (const SlcanItem& item : p.push({data, size})) {
    const CanFrame* f = std::get_if<CanFrame>(&item);
    if (!f) continue;
    const std::string line = slcan_encode(*f);
    SlcanParser again;
    const auto back = again.push({reinterpret_cast<const std::uint8_t*>(line.data()), line.size()});
    if (back.size() != 1 || !std::holds_alternative<CanFrame>(back[0]) || !(std::get<CanFrame>(back[0]) == *f)) {
      std::abort();
    }
  }
  return 0;
}
