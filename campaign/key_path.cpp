#include "campaign/key_path.h"

#include <cctype>

namespace evtol::campaign {
namespace {

std::string step_text(const std::vector<KeyStep>& steps, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (!steps[i].key.empty()) {
      if (!s.empty()) s += '.';
      s += steps[i].key;
    }
    if (steps[i].index) ((s += '[') += std::to_string(*steps[i].index)) += ']';
  }
  return s;
}

std::string keys_of(const YAML::Node& map) {
  std::string k;
  for (const auto& kv : map) {
    if (!k.empty()) k += ", ";
    k += kv.first.as<std::string>();
  }
  return k.empty() ? "none" : k;
}

// One step down from `n`, which is the node at steps[0..i).
YAML::Node child(const YAML::Node& n, const std::vector<KeyStep>& steps, std::size_t i) {
  const KeyStep& s = steps[i];
  YAML::Node c;
  c.reset(n);
  if (!s.key.empty()) {
    if (!c.IsMap()) {
      throw KeyPathError("'" + step_text(steps, i) + "' is not a map, so it has no key '" + s.key + "'");
    }
    const YAML::Node& lookup = c;  // const: a missing key is not added
    if (!lookup[s.key]) {
      throw KeyPathError("no key '" + s.key + "' under '" + step_text(steps, i) + "' (there: " + keys_of(c) + ")");
    }
    YAML::Node next = lookup[s.key];
    c.reset(next);
  }
  if (s.index) {
    std::string here = step_text(steps, i);
    if (!s.key.empty()) {
      if (!here.empty()) here += '.';
      here += s.key;
    }
    if (!c.IsSequence()) throw KeyPathError("'" + here + "' is not a list, so it has no element [" + std::to_string(*s.index) + "]");
    if (*s.index >= c.size()) {
      throw KeyPathError("'" + here + "' has " + std::to_string(c.size()) + " elements, no [" + std::to_string(*s.index) + "]");
    }
    const YAML::Node& lookup = c;
    YAML::Node next = lookup[*s.index];
    c.reset(next);
  }
  return c;
}

}  // namespace

KeyPath KeyPath::parse(const std::string& text) {
  KeyPath p;
  p.text_ = text;
  std::size_t i = 0;
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("'" + text + "' is not a key path (" + why +
                                "; expected keys separated by '.', list elements as [i], e.g. scenario.wind.gusts[0].start_s)");
  };
  while (i < text.size()) {
    KeyStep s;
    while (i < text.size() && text[i] != '.' && text[i] != '[') {
      const char c = text[i];
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) bad(std::string("'") + c + "' in a key");
      s.key += c;
      ++i;
    }
    if (s.key.empty()) bad("an empty key");
    p.steps_.push_back(s);
    while (i < text.size() && text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string::npos || close == i + 1) bad("an index without its number or ']'");
      std::size_t index = 0;
      for (std::size_t k = i + 1; k < close; ++k) {
        if (!std::isdigit(static_cast<unsigned char>(text[k]))) bad("an index that is not a whole number");
        index = index * 10 + static_cast<std::size_t>(text[k] - '0');
        if (index > 1000000) bad("an index over 1000000");
      }
      if (p.steps_.back().index) p.steps_.push_back(KeyStep{"", index});
      else p.steps_.back().index = index;
      i = close + 1;
    }
    if (i < text.size()) {
      if (text[i] != '.') bad("a key after ']' needs a '.'");
      ++i;
      if (i == text.size()) bad("a '.' at the end");
    }
  }
  if (p.steps_.empty()) bad("nothing in it");
  if (p.steps_.front().index) bad("the first key names a document, not a list");
  if (p.steps_.size() < 2) bad("a document, but no key in it");
  return p;
}

YAML::Node find(const YAML::Node& root, const KeyPath& path) {
  YAML::Node n;
  n.reset(root);
  for (std::size_t i = 0; i < path.steps().size(); ++i) {
    YAML::Node next = child(n, path.steps(), i);
    n.reset(next);
  }
  return n;
}

namespace {

// The node `path` names, for writing: every step but the last must exist; the last may be a
// map key not there yet (then the node is added when it is assigned).
YAML::Node writable(YAML::Node& root, const KeyPath& path) {
  const auto& steps = path.steps();
  YAML::Node n;
  n.reset(root);
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    YAML::Node next = child(n, steps, i);
    n.reset(next);
  }
  const KeyStep& last = steps.back();
  if (last.index || !n.IsMap()) return child(n, steps, steps.size() - 1);  // must exist
  return n[last.key];
}

}  // namespace

void assign(YAML::Node& root, const KeyPath& path, const YAML::Node& value) {
  YAML::Node target = writable(root, path);
  target = value;
}

void assign(YAML::Node& root, const KeyPath& path, const std::string& scalar) {
  YAML::Node target = writable(root, path);
  target = scalar;  // a scalar set in place keeps the node's line for errors
}

void remove(YAML::Node& root, const KeyPath& path) {
  const auto& steps = path.steps();
  if (steps.back().index) throw KeyPathError("'" + path.text() + "': only a map key can be removed, not a list element");
  YAML::Node n;
  n.reset(root);
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    YAML::Node next = child(n, steps, i);
    n.reset(next);
  }
  (void)child(n, steps, steps.size() - 1);  // says what is missing
  n.remove(steps.back().key);
}

}  // namespace evtol::campaign
