#include "sim_core/config/battery_config.h"

#include "common/config_node.h"
#include "common/number_text.h"
#include "sim_core/math/interpolation.h"

namespace evtol {

CellParams load_cell_file(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  MapReader m(root);
  CellParams c;
  c.name = m.required_string("name");
  c.source = m.required_string("source");
  c.capacity_ah = m.positive("capacity_ah");

  const ConfigNode soc_node = m.required("soc");
  c.soc = soc_node.as_doubles();
  if (c.soc.size() < 2 || !strictly_increasing(c.soc)) {
    soc_node.fail("must be strictly increasing with >= 2 entries");
  }
  if (c.soc.front() > 0.0 || c.soc.back() < 1.0) {
    soc_node.fail("must cover 0 to 1, got " + number_text(c.soc.front()) + " to " + number_text(c.soc.back()));
  }
  const ConfigNode ocv_node = m.required("ocv_v");
  c.ocv_v = ocv_node.as_doubles();
  if (c.ocv_v.size() != c.soc.size()) {
    ocv_node.fail("expected " + std::to_string(c.soc.size()) + " values (one per soc), got " +
                  std::to_string(c.ocv_v.size()));
  }
  for (std::size_t i = 0; i < c.ocv_v.size(); ++i) {
    if (!(c.ocv_v[i] > 0.0)) ocv_node.element(i).fail("must be > 0 V, got " + number_text(c.ocv_v[i]));
    if (i > 0 && c.ocv_v[i] < c.ocv_v[i - 1]) {
      ocv_node.element(i).fail("must be non-decreasing in soc, got " + number_text(c.ocv_v[i]) + " after " +
                               number_text(c.ocv_v[i - 1]));
    }
  }

  c.r0_ohm = m.positive("r0_ohm");
  const ConfigNode rc_node = m.required("rc");
  const auto pairs = rc_node.elements();
  if (pairs.empty()) rc_node.fail("expected at least one {resistance_ohm, capacitance_f} pair");
  for (const ConfigNode& pair : pairs) {
    MapReader r(pair);
    RcPair rc;
    rc.resistance_ohm = r.positive("resistance_ohm");
    rc.capacitance_f = r.positive("capacitance_f");
    r.finish();
    c.rc.push_back(rc);
  }

  c.min_voltage_v = m.positive("min_voltage_v");
  const ConfigNode vmax = m.required("max_voltage_v");
  c.max_voltage_v = vmax.as_double();
  if (!(c.max_voltage_v > c.min_voltage_v)) {
    vmax.fail("must be > min_voltage_v (" + number_text(c.min_voltage_v) + "), got " + number_text(c.max_voltage_v));
  }
  c.max_discharge_current_a = m.positive("max_discharge_current_a");

  const auto activation = m.optional("resistance_activation_k");
  const auto reference = m.optional("reference_temperature_k");
  if (activation.has_value() != reference.has_value()) {
    (activation ? *activation : *reference)
        .fail("resistance_activation_k and reference_temperature_k go together: give both or neither");
  }
  if (activation) {
    c.resistance_activation_k = activation->as_double();
    if (!(c.resistance_activation_k >= 0.0)) {
      activation->fail("must be >= 0 K, got " + number_text(c.resistance_activation_k));
    }
    c.reference_temperature_k = reference->as_double();
    if (!(c.reference_temperature_k > 0.0)) {
      reference->fail("must be > 0 K, got " + number_text(c.reference_temperature_k));
    }
  }
  m.finish();
  return c;
}

}  // namespace evtol
