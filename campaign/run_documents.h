#pragma once
// The YAML documents one run flies, read from their files and changed in memory before
// they are parsed: the scenario, the mission, and the aircraft and sensor files the
// scenario names (read when first needed, from the scenario's `aircraft` and `sensors`
// keys as they are then). Each run reads its own: nothing is shared between threads.

#include <string>

#include <yaml-cpp/yaml.h>

#include "campaign/campaign_spec.h"

namespace evtol::campaign {

class RunDocuments {
 public:
  // Reads the scenario and mission files (ConfigError naming a file that does not read).
  explicit RunDocuments(const CampaignSpec& spec);

  // The document `name` (scenario, aircraft, sensors, mission); KeyPathError for another name.
  YAML::Node& get(const std::string& name);
  // Its file (for relative paths and errors); reads it first if needed.
  const std::string& file(const std::string& name);
  bool loaded(const std::string& name) const;

  // One of the campaign's `set` entries (KeyPathError when its path is not there).
  void apply(const FixedValue& f);

 private:
  void load_referenced(const std::string& name, const char* key);

  std::string scenario_file_, mission_file_, aircraft_file_, sensors_file_;
  YAML::Node scenario_, mission_, aircraft_, sensors_;
  bool have_aircraft_ = false, have_sensors_ = false;
};

}  // namespace evtol::campaign
