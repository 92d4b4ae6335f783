#include "campaign/run_documents.h"

#include <filesystem>

#include "common/config_node.h"

namespace evtol::campaign {
namespace {

YAML::Node read(const std::string& path) { return ConfigNode::load_file(path).raw(); }

}  // namespace

RunDocuments::RunDocuments(const CampaignSpec& spec)
    : scenario_file_(spec.scenario_file), mission_file_(spec.mission_file) {
  scenario_ = read(scenario_file_);
  mission_ = read(mission_file_);
}

void RunDocuments::load_referenced(const std::string& name, const char* key) {
  namespace fs = std::filesystem;
  const YAML::Node& s = scenario_;
  const YAML::Node ref = s["scenario"] ? YAML::Node(s["scenario"][key]) : YAML::Node();
  if (!ref || !ref.IsScalar()) {
    throw KeyPathError(scenario_file_ + ": scenario." + key + ": expected the " + name + " file's path");
  }
  const std::string path =
      (fs::path(scenario_file_).parent_path() / ref.as<std::string>()).lexically_normal().string();
  if (name == "aircraft") {
    aircraft_ = read(path);
    aircraft_file_ = path;
    have_aircraft_ = true;
  } else {
    sensors_ = read(path);
    sensors_file_ = path;
    have_sensors_ = true;
  }
}

YAML::Node& RunDocuments::get(const std::string& name) {
  if (name == "scenario") return scenario_;
  if (name == "mission") return mission_;
  if (name == "aircraft") {
    if (!have_aircraft_) load_referenced(name, "aircraft");
    return aircraft_;
  }
  if (name == "sensors") {
    if (!have_sensors_) load_referenced(name, "sensors");
    return sensors_;
  }
  throw KeyPathError("no document '" + name + "': a key path starts with scenario, aircraft, sensors or mission");
}

const std::string& RunDocuments::file(const std::string& name) {
  get(name);
  if (name == "scenario") return scenario_file_;
  if (name == "mission") return mission_file_;
  return name == "aircraft" ? aircraft_file_ : sensors_file_;
}

bool RunDocuments::loaded(const std::string& name) const {
  if (name == "aircraft") return have_aircraft_;
  if (name == "sensors") return have_sensors_;
  return name == "scenario" || name == "mission";
}

void RunDocuments::apply(const FixedValue& f) {
  YAML::Node& doc = get(f.path.document());
  if (f.remove) {
    remove(doc, f.path);
  } else {
    assign(doc, f.path, YAML::Load(f.yaml));
  }
}

}  // namespace evtol::campaign
