#include "campaign/run_setup.h"

#include "campaign/run_documents.h"
#include "common/config_node.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/aircraft/cg_shift.h"
#include "sim_core/config/sensor_config.h"

namespace evtol::campaign {

std::vector<Draw> draw_values(const CampaignSpec& spec, int index) {
  const std::uint64_t seed = run_seed(spec.seed, static_cast<std::uint64_t>(index));
  std::vector<Draw> out;
  for (std::size_t k = 0; k < spec.dispersions.size(); ++k) {
    Random rng(stream_seed(seed, k));
    out.push_back(draw(spec.dispersions[k].distribution, rng));
  }
  return out;
}

RunSetup make_run_setup(const CampaignSpec& spec, int index) {
  RunSetup r;
  r.index = index;
  r.seed = run_seed(spec.seed, static_cast<std::uint64_t>(index));
  r.values = draw_values(spec, index);
  RunDocuments docs(spec);
  for (const FixedValue& f : spec.set) docs.apply(f);
  Vec3 cg_shift_body_m = Vec3::Zero();
  for (std::size_t k = 0; k < spec.dispersions.size(); ++k) {
    const Dispersion& d = spec.dispersions[k];
    Draw& v = r.values[k];
    switch (d.target) {
      case Dispersion::Target::kCgShiftX: cg_shift_body_m.x() = v.number; continue;
      case Dispersion::Target::kCgShiftY: cg_shift_body_m.y() = v.number; continue;
      case Dispersion::Target::kCgShiftZ: cg_shift_body_m.z() = v.number; continue;
      case Dispersion::Target::kPath: break;
    }
    YAML::Node& doc = docs.get(d.path->document());
    if (d.apply != Dispersion::Apply::kSet) {
      const double file_value =
          ConfigNode::from_node(find(doc, *d.path), docs.file(d.path->document())).as_double();
      v.number = d.apply == Dispersion::Apply::kAdd ? file_value + v.number : file_value * v.number;
      v.text = number_text(v.number);
    }
    assign(doc, *d.path, v.text);
  }
  r.scenario = load_scenario(ConfigNode::from_node(docs.get("scenario"), docs.file("scenario")));
  if (docs.loaded("sensors")) {
    const ConfigNode root = ConfigNode::from_node(docs.get("sensors"), docs.file("sensors"));
    MapReader m(root);
    r.scenario.sensors = read_sensor_suite(m.required("sensors"));
    m.finish();
  }
  r.aircraft = load_aircraft(ConfigNode::from_node(docs.get("aircraft"), docs.file("aircraft")));
  if (cg_shift_body_m != Vec3::Zero()) shift_centre_of_gravity(r.aircraft, cg_shift_body_m);
  r.controller = fcs::load_controller_config(spec.controller_file);
  r.mission = fcs::load_mission(ConfigNode::from_node(docs.get("mission"), docs.file("mission")));
  return r;
}

}  // namespace evtol::campaign
