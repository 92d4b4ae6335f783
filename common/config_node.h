#pragma once
// Strict YAML reading with errors that name the file, the key path and what was
// expected, e.g.
//   config/rotors/x.yaml: rotor.radius_m: must be > 0, got -1 (line 4)
// A MapReader records which keys were read; finish() rejects every other key, so a
// misspelt key is an error instead of a silently ignored value. Nothing here has
// defaults: callers decide what is optional and say so in their header.

#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace evtol {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConfigNode {
 public:
  // Loads a YAML file; parse errors become ConfigError naming the file and line.
  static ConfigNode load_file(const std::string& path);
  // For tests and generated configs.
  static ConfigNode from_string(const std::string& text, const std::string& file_label);
  // A document read and then changed in memory (a campaign's run): `file_label` names it
  // in errors (the file it came from); the lines are the file's where a node kept its mark.
  static ConfigNode from_node(YAML::Node root, const std::string& file_label);

  const std::string& file() const { return *file_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_null() const { return !node_ || node_.IsNull(); }

  double as_double() const;
  int as_int() const;
  bool as_bool() const;
  std::string as_string() const;
  std::vector<double> as_doubles() const;  // a sequence of numbers

  std::vector<ConfigNode> elements() const;  // a sequence
  ConfigNode child(const std::string& key) const;       // no check of presence
  ConfigNode element(std::size_t i) const;

  const YAML::Node& raw() const { return node_; }

 private:
  ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);
  std::string where() const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

class MapReader {
 public:
  explicit MapReader(const ConfigNode& node);

  ConfigNode required(const std::string& key);
  std::optional<ConfigNode> optional(const std::string& key);

  double required_double(const std::string& key) { return required(key).as_double(); }
  double positive(const std::string& key);       // > 0
  double non_negative(const std::string& key);   // >= 0
  int positive_int(const std::string& key);
  std::string required_string(const std::string& key) { return required(key).as_string(); }
  // One of `choices`; the error lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& choices);

  // Throws for every key present in the map but never read.
  void finish() const;

  const ConfigNode& node() const { return node_; }

 private:
  ConfigNode node_;
  std::set<std::string> read_;
};

}  // namespace evtol
