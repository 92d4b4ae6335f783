// evtol_fit_correction: the VPM correction procedure of paper 4.4 as a tool
// (sim_core/interference/correction_fit.h). Reads a slipstream reference (velocities
// from a vortex-particle run or any higher-fidelity source at a wing's control points,
// over a grid of tilt-transition states), fits the slipstream model's axial and
// tangential factors per state so the strip lift and rolling moment match, and writes
// the table an aircraft file names under interference.correction.
//
//   evtol_fit_correction --reference REF.yaml --aircraft AIRCRAFT.yaml --out TABLE.yaml
//                        [--targets lift|lift+roll]
//
// --targets lift (default, the paper's procedure): one factor per state scales the
// whole distribution so the strip lift matches; lift+roll: separate axial and
// tangential factors match the lift and the rolling moment (correction_fit.h says when
// that is meaningful). The rolling moments are printed either way.
//
// The aircraft file supplies the slipstream parameters (interference.slipstream).
// Exit codes: 0 written, 1 bad input or a failed fit (the message says which), 2 bad
// arguments.

#include <cstdio>
#include <iostream>
#include <string>

#include "common/program_info.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "common/config_node.h"
#include "sim_core/interference/correction_fit.h"
#include "sim_core/math/units.h"

namespace {

constexpr const char* kUsage =
    "usage: evtol_fit_correction --reference REF.yaml --aircraft AIRCRAFT.yaml --out TABLE.yaml\n"
    "                            [--targets lift|lift+roll]\n"
    "       evtol_fit_correction --help | --version\n";

int usage_error(const std::string& e) {
  std::cerr << "evtol_fit_correction: " << e << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  evtol::program::handle_standard_flags(argc, argv, "evtol_fit_correction", kUsage);
  std::string reference, aircraft, out, targets = "lift";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::string* target = nullptr;
    if (a == "--reference") target = &reference;
    else if (a == "--aircraft") target = &aircraft;
    else if (a == "--out") target = &out;
    else if (a == "--targets") target = &targets;
    else return usage_error("unknown argument '" + a + "'");
    if (i + 1 >= argc) return usage_error(a + " needs a value");
    *target = argv[++i];
  }
  if (reference.empty() || aircraft.empty() || out.empty()) {
    return usage_error("--reference, --aircraft and --out are required");
  }
  if (targets != "lift" && targets != "lift+roll") {
    return usage_error("--targets: expected lift or lift+roll, got '" + targets + "'");
  }
  try {
    const evtol::AircraftParams p = evtol::load_aircraft_file(aircraft);
    const evtol::SlipstreamModel model(p.interference.slipstream);
    const evtol::SlipstreamReference ref = evtol::load_slipstream_reference(reference);
    std::vector<evtol::CorrectionFit> fits;
    const evtol::SlipstreamCorrection table = evtol::fit_correction_table(
        model, ref, &fits, targets == "lift" ? evtol::FitTargets::kLift : evtol::FitTargets::kLiftAndRoll);
    std::printf("%8s %6s %8s | %10s %10s %10s | %10s %10s %10s | %8s %8s\n", "tilt_deg", "mu", "alpha_s",
                "lift_ref_N", "plain_N", "fitted_N", "roll_ref", "plain_Nm", "fitted_Nm", "k_axial", "k_tang");
    for (std::size_t n = 0; n < fits.size(); ++n) {
      const auto& c = ref.cases[n];
      const auto& f = fits[n];
      std::printf("%8.1f %6.3f %8.1f | %10.2f %10.2f %10.2f | %10.1f %10.1f %10.1f | %8.4f %8.4f\n",
                  evtol::rad_to_deg(c.tilt_rad), c.mu, evtol::rad_to_deg(c.alpha_s_rad), f.reference.lift_n,
                  f.plain.lift_n, f.fitted.lift_n, f.reference.roll_nm, f.plain.roll_nm, f.fitted.roll_nm, f.k_axial,
                  f.k_tangential);
    }
    evtol::write_slipstream_correction(table, ref.rotor, "evtol_fit_correction --targets " + targets + " from " +
                                                             reference + " (" + ref.source + ")",
                                       out);
    std::printf("# wrote %s\n", out.c_str());
  } catch (const std::exception& e) {
    std::cerr << "evtol_fit_correction: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
