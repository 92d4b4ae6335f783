// libFuzzer target: any bytes into the MAVLink v2 stream parser (io_adapters/mavlink/frame.h),
// in two splits. Every frame it returns must re-encode to a frame the parser accepts again
// with the same id and payload: the parser never crashes, hangs or returns a frame it
// could not have checked.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "io_adapters/mavlink/frame.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace evtol::mavlink;
  Parser p;
  const std::size_t cut = size ? data[0] % (size + 1) : 0;
  std::vector<ParsedFrame> frames = p.push({data, cut});
  for (ParsedFrame& f : p.push({data + cut, size - cut})) frames.push_back(std::move(f));
  for (const ParsedFrame& f : frames) {
    Parser again;
    const std::vector<ParsedFrame> back = again.push(encode_v2(f.message, f.header.sequence, f.header.system_id,
                                                               f.header.component_id));
    if (back.size() != 1 || back[0].header.message_id != f.header.message_id) std::abort();
    const auto a = back[0].message.payload(), b = f.message.payload();
    if (a.size() != b.size() || !std::equal(a.begin(), a.end(), b.begin())) std::abort();
  }
  return 0;
}
