#pragma once
// A DDS sample to and from the bytes that cross the wire (the generated type's own
// serializer: a 4-byte CDR encapsulation header, then the CDR body). Recordings store these
// bytes, so a replayed sample is the one that was sent, bit for bit.

#include <cstdint>
#include <cstring>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace evtol::recording {

template <class PubSubType, class T>
std::vector<std::uint8_t> to_cdr(const T& sample) {
  PubSubType type;
  void* p = const_cast<T*>(&sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(p)());
  if (!type.serialize(p, &payload)) return {};
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

// False where the bytes are not a valid sample of the type.
template <class PubSubType, class T>
bool from_cdr(const std::vector<std::uint8_t>& bytes, T& out) {
  if (bytes.size() < 4) return false;
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);
}

}  // namespace evtol::recording
