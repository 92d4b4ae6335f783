#pragma once
// `evtol_analyze wing`: a lifting-surface file in steady flow over an alpha sweep:
// CL, CDi (induced, from the Kutta-Joukowski forces with the local velocity), Cm
// (about the body origin, reference = first surface's area and mean aerodynamic
// chord), and the spanwise cl of the first surface's right half. --propeller on adds the
// slipstreams of the propellers the wing file lists (interference/propeller_wing.h).

#include <optional>
#include <string>

#include "sim_core/apps/analysis_table.h"

namespace evtol::app {

struct WingAnalysisOptions {
  std::string config_path;
  Sweep alpha_deg;
  double beta_deg = 0.0;
  double speed_mps = 50.0;
  double altitude_m = 0.0;
  bool propellers = false;
  std::optional<std::string> csv_path;
};

// Integrated coefficients per alpha (first table) and spanwise cl (second: one
// column per alpha).
std::pair<Table, Table> run_wing_analysis(const WingAnalysisOptions& o);

}  // namespace evtol::app
