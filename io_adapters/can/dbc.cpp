#include "io_adapters/can/dbc.h"

#include "io_adapters/can/can_frame.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace evtol::can {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool starts_with(const std::string& s, const char* k) {
  const std::string key(k);
  return s.compare(0, key.size(), key) == 0 && (s.size() == key.size() || s[key.size()] == ' ' || s[key.size()] == ':' ||
                                                 s[key.size()] == '\t');
}

double number(const std::string& s, const std::string& where, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::logic_error&) {
    used = 0;
  }
  if (used == 0 || trim(s.substr(used)) != "" || !std::isfinite(v)) {
    throw DbcError(where + ": " + what + " '" + s + "' is not a number");
  }
  return v;
}

// A decimal integer from a regex group (digits only) that fits `max`.
std::uint64_t integer(const std::string& digits, const std::string& where, const char* what, std::uint64_t max) {
  std::uint64_t v = 0;
  for (char c : digits) {
    const auto d = static_cast<std::uint64_t>(c - '0');
    if (v > (max - d) / 10) throw DbcError(where + ": " + what + " " + digits + " is too large (at most " + std::to_string(max) + ")");
    v = v * 10 + d;
  }
  return v;
}

// The byte-and-bit positions a signal covers, as bit indices 0..8*len-1 (bit n = byte
// n/8, bit n%8), in order from its least to its most significant bit.
std::vector<int> bits_of(const DbcSignal& s) {
  std::vector<int> bits(static_cast<std::size_t>(s.length));
  if (s.little_endian) {
    for (int i = 0; i < s.length; ++i) bits[static_cast<std::size_t>(i)] = s.start_bit + i;
  } else {  // Motorola: start bit is the MSB, numbered in the DBC's sawtooth order
    int pos = s.start_bit;
    for (int i = s.length - 1; i >= 0; --i) {
      bits[static_cast<std::size_t>(i)] = pos;
      pos = pos % 8 == 0 ? pos + 15 : pos - 1;
    }
  }
  return bits;
}

}  // namespace

std::uint64_t DbcSignal::raw(std::span<const std::uint8_t> data) const {
  std::uint64_t v = 0;
  const std::vector<int> bits = bits_of(*this);
  for (int i = length - 1; i >= 0; --i) {
    const int b = bits[static_cast<std::size_t>(i)];
    const std::size_t byte = static_cast<std::size_t>(b / 8);
    const std::uint64_t bit = byte < data.size() ? (data[byte] >> (b % 8)) & 1u : 0u;
    v = v << 1 | bit;
  }
  return v;
}

double DbcSignal::decode(std::span<const std::uint8_t> data) const {
  const std::uint64_t r = raw(data);
  double v;
  if (is_signed && length < 64 && (r >> (length - 1)) & 1u) {
    v = static_cast<double>(static_cast<std::int64_t>(r | (~std::uint64_t{0} << length)));
  } else if (is_signed) {
    v = static_cast<double>(static_cast<std::int64_t>(r));
  } else {
    v = static_cast<double>(r);
  }
  return v * factor + offset;
}

bool DbcSignal::encode(double physical, std::span<std::uint8_t> data) const {
  double r = std::round((physical - offset) / factor);
  const double lo = is_signed ? -std::ldexp(1.0, length - 1) : 0.0;
  const double hi = is_signed ? std::ldexp(1.0, length - 1) - 1.0 : std::ldexp(1.0, length) - 1.0;
  bool ok = true;
  if (!(r >= lo)) r = lo, ok = false;  // also NaN
  if (r > hi) r = hi, ok = false;
  const std::uint64_t u = is_signed ? static_cast<std::uint64_t>(static_cast<std::int64_t>(r))
                                    : static_cast<std::uint64_t>(r);
  const std::vector<int> bits = bits_of(*this);
  for (int i = 0; i < length; ++i) {
    const int b = bits[static_cast<std::size_t>(i)];
    const std::size_t byte = static_cast<std::size_t>(b / 8);
    if (byte >= data.size()) continue;
    const auto mask = static_cast<std::uint8_t>(1u << (b % 8));
    if ((u >> i) & 1u) data[byte] = static_cast<std::uint8_t>(data[byte] | mask);
    else data[byte] = static_cast<std::uint8_t>(data[byte] & ~mask);
  }
  return ok;
}

const DbcSignal* DbcMessage::signal(const std::string& n) const {
  for (const DbcSignal& s : signals) {
    if (s.name == n) return &s;
  }
  return nullptr;
}

const DbcMessage* Dbc::message(std::uint32_t id, bool extended) const {
  for (const DbcMessage& m : messages) {
    if (m.id == id && m.extended == extended) return &m;
  }
  return nullptr;
}

const DbcMessage* Dbc::message(const std::string& n) const {
  for (const DbcMessage& m : messages) {
    if (m.name == n) return &m;
  }
  return nullptr;
}

Dbc parse_dbc(const std::string& text, const std::string& file) {
  static const std::regex bo(R"(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)");
  static const std::regex sg(
      R"re(^SG_\s+(\w+)\s*(M|m\d+)?\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(([^,]+),([^)]+)\)\s*\[([^|]*)\|([^\]]*)\]\s*"([^"]*)"\s*(.*)$)re");
  static const std::regex cycle(R"re(^BA_\s+"GenMsgCycleTime"\s+BO_\s+(\d+)\s+(\d+)\s*;\s*$)re");
  // Statements we read and ignore (they end at a ';' outside quotes, maybe lines later).
  static const char* ignored[] = {"CM_", "BA_DEF_", "BA_DEF_DEF_", "BA_", "VAL_", "VAL_TABLE_", "BO_TX_BU_",
                                  "SIG_GROUP_", "EV_", "ENVVAR_DATA_", "SGTYPE_", "BA_DEF_REL_", "BA_REL_",
                                  "BA_DEF_DEF_REL_", "BU_SG_REL_", "BU_EV_REL_", "BU_BO_REL_", "CAT_DEF_", "CAT_",
                                  "FILTER", "SIG_TYPE_REF_", "NS_DESC_"};
  Dbc db;
  db.file = file;
  std::istringstream in(text);
  std::string raw_line;
  int n = 0;
  bool in_ns = false, in_statement = false, quoted = false;
  DbcMessage* current = nullptr;
  auto where = [&] { return file + ":" + std::to_string(n); };
  auto skip_statement = [&](const std::string& l) {  // true while the statement goes on after this line
    for (char c : l) {
      if (c == '"') quoted = !quoted;
      if (c == ';' && !quoted) return false;
    }
    return true;
  };
  while (std::getline(in, raw_line)) {
    ++n;
    const std::string l = trim(raw_line);
    if (in_statement) {
      in_statement = skip_statement(l);
      continue;
    }
    if (in_ns) {
      if (!raw_line.empty() && (raw_line[0] == ' ' || raw_line[0] == '\t')) continue;  // a symbol name
      in_ns = false;
    }
    if (l.empty() || starts_with(l, "//")) continue;
    if (starts_with(l, "VERSION")) continue;
    if (starts_with(l, "NS_")) {
      in_ns = true;
      continue;
    }
    if (starts_with(l, "BS_")) continue;
    if (starts_with(l, "BU_")) {
      std::istringstream names(trim(l.substr(l.find(':') + 1)));
      for (std::string node; names >> node;) db.nodes.push_back(node);
      current = nullptr;
      continue;
    }
    if (starts_with(l, "BO_")) {
      std::smatch m;
      if (!std::regex_match(l, m, bo)) throw DbcError(where() + ": expected BO_ <id> <name>: <length> <transmitter>");
      DbcMessage msg;
      const std::uint64_t id = integer(m[1], where(), "id", 0xFFFFFFFFu);
      msg.extended = (id & 0x80000000u) != 0;
      msg.id = static_cast<std::uint32_t>(id & 0x1FFFFFFFu);
      if (id > 0xFFFFFFFFu || (!msg.extended && msg.id > 0x7FF)) {
        throw DbcError(where() + ": id " + m[1].str() + " is neither an 11-bit id nor a 29-bit id with bit 31 set");
      }
      msg.name = m[2];
      msg.length = static_cast<int>(integer(m[3], where(), "length", 64));
      if (msg.length < 0 || msg.length > 64 || dlc_for_length(msg.length, true) < 0) {
        throw DbcError(where() + ": message " + msg.name + ": length " + m[3].str() + " is not a CAN or CAN FD length");
      }
      msg.transmitter = m[4];
      msg.line = n;
      if (db.message(msg.id, msg.extended)) throw DbcError(where() + ": id " + m[1].str() + " defined twice");
      if (db.message(msg.name)) throw DbcError(where() + ": message name " + msg.name + " defined twice");
      db.messages.push_back(msg);
      current = &db.messages.back();
      continue;
    }
    if (starts_with(l, "SG_")) {
      if (!current) throw DbcError(where() + ": SG_ outside a BO_");
      std::smatch m;
      if (!std::regex_match(l, m, sg)) {
        throw DbcError(where() + ": expected SG_ <name> : <start>|<length>@<0|1><+|-> (<factor>,<offset>) "
                                 "[<min>|<max>] \"<unit>\" <receivers>");
      }
      if (m[2].matched) throw DbcError(where() + ": signal " + m[1].str() + ": multiplexed signals are not supported");
      DbcSignal s;
      s.name = m[1];
      s.start_bit = static_cast<int>(integer(m[3], where(), "start bit", 511));
      s.length = static_cast<int>(integer(m[4], where(), "length", 64));
      s.little_endian = m[5] == "1";
      s.is_signed = m[6] == "-";
      s.factor = number(m[7], where(), "factor");
      s.offset = number(m[8], where(), "offset");
      s.min = trim(m[9]).empty() ? 0.0 : number(m[9], where(), "min");
      s.max = trim(m[10]).empty() ? 0.0 : number(m[10], where(), "max");
      s.unit = m[11];
      std::string receivers = m[12];
      for (char& c : receivers) {
        if (c == ',') c = ' ';
      }
      std::istringstream rs(receivers);
      for (std::string r; rs >> r;) s.receivers.push_back(r);
      s.line = n;
      if (s.length < 1 || s.length > 64) throw DbcError(where() + ": signal " + s.name + ": length must be 1..64");
      if (s.factor == 0.0) throw DbcError(where() + ": signal " + s.name + ": factor must not be 0");
      if (current->signal(s.name)) throw DbcError(where() + ": signal " + s.name + " defined twice in " + current->name);
      std::set<int> used;
      for (const DbcSignal& o : current->signals) {
        for (int b : bits_of(o)) used.insert(b);
      }
      for (int b : bits_of(s)) {
        if (b < 0 || b >= 8 * current->length) {
          throw DbcError(where() + ": signal " + s.name + " reaches bit " + std::to_string(b) + ", outside the " +
                         std::to_string(current->length) + " bytes of " + current->name);
        }
        if (used.count(b)) {
          throw DbcError(where() + ": signal " + s.name + " overlaps another signal of " + current->name + " at bit " +
                         std::to_string(b));
        }
      }
      current->signals.push_back(s);
      continue;
    }
    current = nullptr;
    if (starts_with(l, "SIG_VALTYPE_")) throw DbcError(where() + ": float signals (SIG_VALTYPE_) are not supported");
    {
      std::smatch m;
      if (std::regex_match(l, m, cycle)) {
        const std::uint64_t id = integer(m[1], where(), "id", 0xFFFFFFFFu);
        const bool ext = (id & 0x80000000u) != 0;
        DbcMessage* msg = nullptr;
        for (DbcMessage& d : db.messages) {
          if (d.id == static_cast<std::uint32_t>(id & 0x1FFFFFFFu) && d.extended == ext) msg = &d;
        }
        if (!msg) throw DbcError(where() + ": GenMsgCycleTime for id " + m[1].str() + ", which no BO_ defines");
        msg->cycle_time_ms = static_cast<int>(integer(m[2], where(), "cycle time", 3600000));
        continue;
      }
    }
    bool known = false;
    for (const char* k : ignored) {
      if (starts_with(l, k)) {
        known = true;
        quoted = false;
        in_statement = skip_statement(l);
        break;
      }
    }
    if (!known) throw DbcError(where() + ": unknown statement '" + l.substr(0, l.find_first_of(" :")) + "'");
  }
  if (in_statement) throw DbcError(file + ": the statement at the end is not closed with ';'");
  return db;
}

Dbc load_dbc(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw DbcError(path + ": cannot read the DBC file");
  std::stringstream s;
  s << f.rdbuf();
  return parse_dbc(s.str(), path);
}

}  // namespace evtol::can
