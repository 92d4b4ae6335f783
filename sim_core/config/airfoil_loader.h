#pragma once
// Reads an airfoil file of config/airfoils/ (format in config/airfoils/README.md)
// into an AirfoilTable. Every error names the file, the key path and the
// expectation; unknown keys are errors.

#include <memory>
#include <string>

#include "sim_core/aero/airfoil_table.h"

namespace evtol {

std::shared_ptr<const AirfoilTable> load_airfoil(const std::string& path);

}  // namespace evtol
