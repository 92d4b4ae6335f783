#include "io_adapters/mavlink/message.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "io_adapters/mavlink/crc.h"

namespace evtol::mavlink {

int element_size(FieldType t) {
  switch (t) {
    case FieldType::kU8: case FieldType::kI8: case FieldType::kChar: return 1;
    case FieldType::kU16: case FieldType::kI16: return 2;
    case FieldType::kU32: case FieldType::kI32: case FieldType::kF32: return 4;
    case FieldType::kU64: case FieldType::kI64: case FieldType::kF64: return 8;
  }
  return 1;
}

const char* type_name(FieldType t) {
  switch (t) {
    case FieldType::kU8: return "uint8_t";
    case FieldType::kI8: return "int8_t";
    case FieldType::kU16: return "uint16_t";
    case FieldType::kI16: return "int16_t";
    case FieldType::kU32: return "uint32_t";
    case FieldType::kI32: return "int32_t";
    case FieldType::kU64: return "uint64_t";
    case FieldType::kI64: return "int64_t";
    case FieldType::kF32: return "float";
    case FieldType::kF64: return "double";
    case FieldType::kChar: return "char";
  }
  return "?";
}

void MessageDef::finalize() {
  const int n = static_cast<int>(fields.size());
  wire_order.clear();
  for (int i = 0; i < n; ++i) {
    if (!fields[static_cast<std::size_t>(i)].extension) wire_order.push_back(i);
  }
  std::stable_sort(wire_order.begin(), wire_order.end(), [&](int a, int b) {
    return element_size(fields[static_cast<std::size_t>(a)].type) > element_size(fields[static_cast<std::size_t>(b)].type);
  });
  for (int i = 0; i < n; ++i) {
    if (fields[static_cast<std::size_t>(i)].extension) wire_order.push_back(i);
  }
  offset.assign(static_cast<std::size_t>(n), 0);
  int at = 0;
  for (int i : wire_order) {
    const FieldDef& f = fields[static_cast<std::size_t>(i)];
    offset[static_cast<std::size_t>(i)] = at;
    at += element_size(f.type) * f.array;
  }
  payload_length = at;
  // CRC_EXTRA: the message name and every base field's type and name (and array
  // length) in wire order, each followed by a space; folded to 8 bits.
  std::uint16_t crc = 0xFFFF;
  crc_accumulate(name + " ", crc);
  for (int i : wire_order) {
    const FieldDef& f = fields[static_cast<std::size_t>(i)];
    if (f.extension) continue;
    crc_accumulate(std::string(type_name(f.type)) + " ", crc);
    crc_accumulate(f.name + " ", crc);
    if (f.array > 1) crc_accumulate(static_cast<std::uint8_t>(f.array), crc);
  }
  crc_extra = static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

int MessageDef::field_index(std::string_view n) const {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

namespace {

MessageDef make(std::uint32_t id, const char* name, std::vector<FieldDef> fields) {
  MessageDef d;
  d.id = id;
  d.name = name;
  d.fields = std::move(fields);
  d.finalize();
  return d;
}

using F = FieldType;

}  // namespace

const MessageDef& heartbeat() {
  static const MessageDef d = make(0, "HEARTBEAT",
                                   {{"type", F::kU8}, {"autopilot", F::kU8}, {"base_mode", F::kU8},
                                    {"custom_mode", F::kU32}, {"system_status", F::kU8},
                                    {"mavlink_version", F::kU8, 1, false, true}});
  return d;
}

const MessageDef& system_time() {
  static const MessageDef d = make(2, "SYSTEM_TIME", {{"time_unix_usec", F::kU64}, {"time_boot_ms", F::kU32}});
  return d;
}

const MessageDef& hil_sensor() {
  static const MessageDef d =
      make(107, "HIL_SENSOR",
           {{"time_usec", F::kU64}, {"xacc", F::kF32}, {"yacc", F::kF32}, {"zacc", F::kF32}, {"xgyro", F::kF32},
            {"ygyro", F::kF32}, {"zgyro", F::kF32}, {"xmag", F::kF32}, {"ymag", F::kF32}, {"zmag", F::kF32},
            {"abs_pressure", F::kF32}, {"diff_pressure", F::kF32}, {"pressure_alt", F::kF32},
            {"temperature", F::kF32}, {"fields_updated", F::kU32}, {"id", F::kU8, 1, true}});
  return d;
}

const MessageDef& hil_gps() {
  static const MessageDef d =
      make(113, "HIL_GPS",
           {{"time_usec", F::kU64}, {"fix_type", F::kU8}, {"lat", F::kI32}, {"lon", F::kI32}, {"alt", F::kI32},
            {"eph", F::kU16}, {"epv", F::kU16}, {"vel", F::kU16}, {"vn", F::kI16}, {"ve", F::kI16},
            {"vd", F::kI16}, {"cog", F::kU16}, {"satellites_visible", F::kU8}, {"id", F::kU8, 1, true},
            {"yaw", F::kU16, 1, true}});
  return d;
}

const MessageDef& hil_state_quaternion() {
  static const MessageDef d =
      make(115, "HIL_STATE_QUATERNION",
           {{"time_usec", F::kU64}, {"attitude_quaternion", F::kF32, 4}, {"rollspeed", F::kF32},
            {"pitchspeed", F::kF32}, {"yawspeed", F::kF32}, {"lat", F::kI32}, {"lon", F::kI32}, {"alt", F::kI32},
            {"vx", F::kI16}, {"vy", F::kI16}, {"vz", F::kI16}, {"ind_airspeed", F::kU16},
            {"true_airspeed", F::kU16}, {"xacc", F::kI16}, {"yacc", F::kI16}, {"zacc", F::kI16}});
  return d;
}

const MessageDef& hil_actuator_controls() {
  static const MessageDef d = make(93, "HIL_ACTUATOR_CONTROLS",
                                   {{"time_usec", F::kU64}, {"controls", F::kF32, 16}, {"mode", F::kU8},
                                    {"flags", F::kU64}});
  return d;
}

const MessageDef& hil_rc_inputs_raw() {
  std::vector<FieldDef> f{{"time_usec", F::kU64}};
  static const MessageDef d = [&] {
    for (int i = 1; i <= 12; ++i) f.push_back({"chan" + std::to_string(i) + "_raw", F::kU16});
    f.push_back({"rssi", F::kU8});
    return make(92, "HIL_RC_INPUTS_RAW", f);
  }();
  return d;
}

const MessageDef& command_long() {
  static const MessageDef d = make(76, "COMMAND_LONG",
                                   {{"target_system", F::kU8}, {"target_component", F::kU8}, {"command", F::kU16},
                                    {"confirmation", F::kU8}, {"param1", F::kF32}, {"param2", F::kF32},
                                    {"param3", F::kF32}, {"param4", F::kF32}, {"param5", F::kF32},
                                    {"param6", F::kF32}, {"param7", F::kF32}});
  return d;
}

const MessageDef& command_ack() {
  static const MessageDef d = make(77, "COMMAND_ACK",
                                   {{"command", F::kU16}, {"result", F::kU8}, {"progress", F::kU8, 1, true},
                                    {"result_param2", F::kI32, 1, true}, {"target_system", F::kU8, 1, true},
                                    {"target_component", F::kU8, 1, true}});
  return d;
}

const MessageDef* find_message(std::uint32_t id) {
  for (const MessageDef* d : {&heartbeat(), &system_time(), &hil_sensor(), &hil_gps(), &hil_state_quaternion(),
                              &hil_actuator_controls(), &hil_rc_inputs_raw(), &command_long(), &command_ack()}) {
    if (d->id == id) return d;
  }
  return nullptr;
}

std::uint8_t* Message::at(std::string_view field, int index, const FieldDef** out) const {
  const int i = def_->field_index(field);
  if (i < 0) throw std::invalid_argument(def_->name + ": no field '" + std::string(field) + "'");
  const FieldDef& f = def_->fields[static_cast<std::size_t>(i)];
  if (index < 0 || index >= f.array) {
    throw std::invalid_argument(def_->name + "." + f.name + ": index " + std::to_string(index) + " out of [0, " +
                                std::to_string(f.array) + ")");
  }
  *out = &f;
  return const_cast<std::uint8_t*>(payload_.data()) + def_->offset[static_cast<std::size_t>(i)] +
         index * element_size(f.type);
}

namespace {

template <class T>
void put(std::uint8_t* p, T v) {  // little endian on every host
  for (std::size_t k = 0; k < sizeof(T); ++k) p[k] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * k));
}
template <class T>
T take(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < sizeof(T); ++k) v |= static_cast<std::uint64_t>(p[k]) << (8 * k);
  return static_cast<T>(v);
}

template <class T>
void put_checked(std::uint8_t* p, double v, const std::string& what) {
  if (!std::isfinite(v) || v < static_cast<double>(std::numeric_limits<T>::lowest()) ||
      v > static_cast<double>(std::numeric_limits<T>::max())) {
    throw std::out_of_range(what + ": " + std::to_string(v) + " does not fit");
  }
  put<T>(p, static_cast<T>(std::llround(v)));
}

}  // namespace

void Message::set(std::string_view field, double v, int index) {
  const FieldDef* f = nullptr;
  std::uint8_t* p = at(field, index, &f);
  const std::string what = def_->name + "." + f->name;
  switch (f->type) {
    case F::kU8: case F::kChar: put_checked<std::uint8_t>(p, v, what); break;
    case F::kI8: put_checked<std::int8_t>(p, v, what); break;
    case F::kU16: put_checked<std::uint16_t>(p, v, what); break;
    case F::kI16: put_checked<std::int16_t>(p, v, what); break;
    case F::kU32: put_checked<std::uint32_t>(p, v, what); break;
    case F::kI32: put_checked<std::int32_t>(p, v, what); break;
    case F::kU64: case F::kI64:
      if (!(v >= 0.0 && v < 9007199254740992.0)) throw std::out_of_range(what + ": use set_u64");
      put<std::uint64_t>(p, static_cast<std::uint64_t>(v));
      break;
    case F::kF32: {
      const float x = static_cast<float>(v);
      std::uint32_t bits;
      std::memcpy(&bits, &x, 4);
      put<std::uint32_t>(p, bits);
      break;
    }
    case F::kF64: {
      std::uint64_t bits;
      std::memcpy(&bits, &v, 8);
      put<std::uint64_t>(p, bits);
      break;
    }
  }
}

double Message::get(std::string_view field, int index) const {
  const FieldDef* f = nullptr;
  const std::uint8_t* p = at(field, index, &f);
  switch (f->type) {
    case F::kU8: case F::kChar: return take<std::uint8_t>(p);
    case F::kI8: return take<std::int8_t>(p);
    case F::kU16: return take<std::uint16_t>(p);
    case F::kI16: return take<std::int16_t>(p);
    case F::kU32: return take<std::uint32_t>(p);
    case F::kI32: return take<std::int32_t>(p);
    case F::kU64: return static_cast<double>(take<std::uint64_t>(p));
    case F::kI64: return static_cast<double>(take<std::int64_t>(p));
    case F::kF32: {
      const std::uint32_t bits = take<std::uint32_t>(p);
      float x;
      std::memcpy(&x, &bits, 4);
      return x;
    }
    case F::kF64: {
      const std::uint64_t bits = take<std::uint64_t>(p);
      double x;
      std::memcpy(&x, &bits, 8);
      return x;
    }
  }
  return 0.0;
}

void Message::set_u64(std::string_view field, std::uint64_t v, int index) {
  const FieldDef* f = nullptr;
  std::uint8_t* p = at(field, index, &f);
  if (element_size(f->type) != 8) throw std::invalid_argument(def_->name + "." + f->name + " is not 64-bit");
  put<std::uint64_t>(p, v);
}

std::uint64_t Message::get_u64(std::string_view field, int index) const {
  const FieldDef* f = nullptr;
  const std::uint8_t* p = at(field, index, &f);
  if (element_size(f->type) != 8) throw std::invalid_argument(def_->name + "." + f->name + " is not 64-bit");
  return take<std::uint64_t>(p);
}

}  // namespace evtol::mavlink
