// The paper aircraft's actuators, read once (what the wire codecs take; the physics is
// not built).
#pragma once

#include <string>

#include "idl/contract/actuator_layout.h"

namespace evtol::test {

inline const ActuatorLayout& paper_actuators() {
  static const ActuatorLayout a = load_actuator_layout(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml");
  return a;
}

}  // namespace evtol::test
