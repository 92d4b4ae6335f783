#pragma once
// MAVLink v2 messages as data: a message definition (fields in XML order, as in
// mavlink/message_definitions/v1.0/common.xml) from which the wire order (fields sorted
// by element size, largest first, stable; extension fields after, in XML order), the
// offsets, the payload length and CRC_EXTRA follow by the MAVLink rules. A Message holds
// the full-length payload bytes (little endian) with typed access by field name.
// Our own implementation of the published protocol (mavlink.io "Serialization",
// "CRC_EXTRA calculation"); no generated code.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace evtol::mavlink {

enum class FieldType { kU8, kI8, kU16, kI16, kU32, kI32, kU64, kI64, kF32, kF64, kChar };

struct FieldDef {
  std::string name;
  FieldType type;
  int array = 1;           // element count (float[16] -> 16)
  bool extension = false;  // after <extensions/>: not in CRC_EXTRA, sent last
  bool mavlink_version = false;  // HEARTBEAT's uint8_t_mavlink_version
};

struct MessageDef {
  std::uint32_t id = 0;
  std::string name;
  std::vector<FieldDef> fields;  // XML order

  // Derived by finalize():
  std::vector<int> wire_order;    // indices into fields
  std::vector<int> offset;        // byte offset per field (by XML index)
  int payload_length = 0;         // with extensions
  std::uint8_t crc_extra = 0;
  void finalize();
  int field_index(std::string_view name) const;  // -1 if none
};

int element_size(FieldType t);
const char* type_name(FieldType t);  // as in the XML ("uint8_t", "float", ...)

// The messages the HIL adapter speaks (common.xml).
const MessageDef& heartbeat();
const MessageDef& system_time();
const MessageDef& hil_sensor();
const MessageDef& hil_gps();
const MessageDef& hil_state_quaternion();
const MessageDef& hil_actuator_controls();
const MessageDef& hil_rc_inputs_raw();
const MessageDef& command_long();  // MAV_CMD_SET_MESSAGE_INTERVAL (511) comes in one
const MessageDef& command_ack();
// By id; nullptr for a message we do not know.
const MessageDef* find_message(std::uint32_t id);

class Message {
 public:
  explicit Message(const MessageDef& def) : def_(&def), payload_(static_cast<std::size_t>(def.payload_length), 0) {}

  const MessageDef& def() const { return *def_; }
  std::span<const std::uint8_t> payload() const { return payload_; }
  std::vector<std::uint8_t>& payload_bytes() { return payload_; }

  // Numeric access with the field's wire type; throws std::invalid_argument for an
  // unknown field or index, std::out_of_range for a value the type cannot hold.
  void set(std::string_view field, double value, int index = 0);
  double get(std::string_view field, int index = 0) const;
  // Exact 64-bit access (time_usec, flags).
  void set_u64(std::string_view field, std::uint64_t value, int index = 0);
  std::uint64_t get_u64(std::string_view field, int index = 0) const;

 private:
  std::uint8_t* at(std::string_view field, int index, const FieldDef** f) const;
  const MessageDef* def_;
  std::vector<std::uint8_t> payload_;
};

}  // namespace evtol::mavlink
