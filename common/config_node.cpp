#include "common/config_node.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace evtol {
namespace {

std::string join_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

int line_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

// YAML 1.2 (3.2.1.1) requires a mapping's keys to be unique; yaml-cpp keeps every pair and
// answers a lookup with the first, so a key given twice would be read silently as its first
// value. Each map of the document is checked, with the path and both lines in the error.
void check_unique_keys(const YAML::Node& n, const std::string& file, const std::string& path, int depth) {
  if (depth > 64) throw ConfigError(file + ": " + path + ": nested more than 64 levels deep");
  if (n.IsMap()) {
    std::map<std::string, int> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "(a non-scalar key)";
      const auto [it, fresh] = seen.emplace(key, line_of(kv.first));
      if (!fresh) {
        throw ConfigError(file + ": " + join_path(path, key) + ": the key is given twice (lines " +
                          std::to_string(it->second) + " and " + std::to_string(line_of(kv.first)) +
                          "); each key may appear once");
      }
      check_unique_keys(kv.second, file, join_path(path, key), depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      check_unique_keys(n[i], file, path + "[" + std::to_string(i) + "]", depth + 1);
    }
  }
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return from_string(text.str(), path);
}

ConfigNode ConfigNode::from_string(const std::string& text, const std::string& file_label) {
  auto file = std::make_shared<const std::string>(file_label);
  try {
    YAML::Node root = YAML::Load(text);
    check_unique_keys(root, file_label, "", 0);
    return ConfigNode(std::move(root), file, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_label + ": line " + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
}

ConfigNode ConfigNode::from_node(YAML::Node root, const std::string& file_label) {
  check_unique_keys(root, file_label, "", 0);
  return ConfigNode(std::move(root), std::make_shared<const std::string>(file_label), "");
}

std::string ConfigNode::where() const {
  std::string w = *file_ + ": " + (path_.empty() ? "(top level)" : path_);
  return w;
}

void ConfigNode::fail(const std::string& message) const {
  std::string line;
  if (node_ && !node_.Mark().is_null()) line = " (line " + std::to_string(node_.Mark().line + 1) + ")";
  throw ConfigError(where() + ": " + message + line);
}

double ConfigNode::as_double() const {
  if (!node_ || !node_.IsScalar()) fail("expected a number");
  try {
    const double v = node_.as<double>();
    if (!std::isfinite(v)) fail("expected a finite number, got " + node_.Scalar());
    return v;
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
}

int ConfigNode::as_int() const {
  if (!node_ || !node_.IsScalar()) fail("expected an integer");
  try {
    return node_.as<int>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
}

bool ConfigNode::as_bool() const {
  if (!node_ || !node_.IsScalar()) fail("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got '" + node_.Scalar() + "'");
  }
}

std::string ConfigNode::as_string() const {
  if (!node_ || !node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> ConfigNode::as_doubles() const {
  if (!node_ || !node_.IsSequence()) fail("expected a list of numbers");
  std::vector<double> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(element(i).as_double());
  return out;
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!node_ || !node_.IsSequence()) fail("expected a list");
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(element(i));
  return out;
}

ConfigNode ConfigNode::child(const std::string& key) const {
  return ConfigNode(node_[key], file_, join_path(path_, key));
}

ConfigNode ConfigNode::element(std::size_t i) const {
  return ConfigNode(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

MapReader::MapReader(const ConfigNode& node) : node_(node) {
  if (!node.is_map()) node.fail("expected a map of keys");
}

ConfigNode MapReader::required(const std::string& key) {
  read_.insert(key);
  ConfigNode c = node_.child(key);
  if (!node_.raw()[key]) {
    node_.fail("missing required key '" + key + "'");
  }
  return c;
}

std::optional<ConfigNode> MapReader::optional(const std::string& key) {
  read_.insert(key);
  if (!node_.raw()[key]) return std::nullopt;
  return node_.child(key);
}

double MapReader::positive(const std::string& key) {
  ConfigNode c = required(key);
  const double v = c.as_double();
  if (!(v > 0.0)) c.fail("must be > 0, got " + format_number(v));
  return v;
}

double MapReader::non_negative(const std::string& key) {
  ConfigNode c = required(key);
  const double v = c.as_double();
  if (!(v >= 0.0)) c.fail("must be >= 0, got " + format_number(v));
  return v;
}

int MapReader::positive_int(const std::string& key) {
  ConfigNode c = required(key);
  const int v = c.as_int();
  if (v <= 0) c.fail("must be a positive integer, got " + std::to_string(v));
  return v;
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& choices) {
  ConfigNode c = required(key);
  const std::string v = c.as_string();
  for (const auto& ch : choices) {
    if (v == ch) return v;
  }
  std::string list;
  for (const auto& ch : choices) list += (list.empty() ? "" : ", ") + ch;
  c.fail("must be one of {" + list + "}, got '" + v + "'");
}

void MapReader::finish() const {
  for (const auto& kv : node_.raw()) {
    const std::string key = kv.first.as<std::string>();
    if (!read_.count(key)) {
      ConfigNode(node_.child(key)).fail("unknown key '" + key + "'");
    }
  }
}

}  // namespace evtol
