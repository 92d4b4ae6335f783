#pragma once
// A key path into a YAML document, as a campaign file names the value it disperses:
//   scenario.wind.mean.speed_mps        map keys, separated by '.'
//   scenario.wind.gusts[0].start_s      [i]: element i of a list
//   aircraft.components[2].hub_position_body_m[0]
// The first key names the document (scenario, aircraft, sensors, mission) and is also that
// document's top-level key. Lookups that fail say which key was missing, under which path,
// and what is there instead.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace evtol::campaign {

struct KeyStep {
  std::string key;                   // empty for a list index after the first step
  std::optional<std::size_t> index;  // [i]
};

class KeyPath {
 public:
  // Throws std::invalid_argument saying what is wrong with `text`.
  static KeyPath parse(const std::string& text);

  const std::string& text() const { return text_; }
  const std::string& document() const { return steps_.front().key; }
  const std::vector<KeyStep>& steps() const { return steps_; }

 private:
  std::string text_;
  std::vector<KeyStep> steps_;
};

// The errors of the functions below: what was missing and where.
class KeyPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The node at `path` in `root` (a document whose top-level key is path.document()).
YAML::Node find(const YAML::Node& root, const KeyPath& path);
// Sets the value at `path`: every step but the last must exist; the last may be a new map key.
void assign(YAML::Node& root, const KeyPath& path, const YAML::Node& value);
void assign(YAML::Node& root, const KeyPath& path, const std::string& scalar);
// Removes a map key (the last step must be a key that exists).
void remove(YAML::Node& root, const KeyPath& path);

}  // namespace evtol::campaign
