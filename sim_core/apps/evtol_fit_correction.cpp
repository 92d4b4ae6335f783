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

#include "common/cli.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "common/config_node.h"
#include "sim_core/interference/correction_fit.h"
#include "sim_core/math/units.h"

namespace {

constexpr const char* kDescription =
    "The VPM correction procedure of paper 4.4: fits the slipstream model's axial and tangential factors per "
    "state of a slipstream reference (velocities at a wing's control points over a grid of tilt-transition "
    "states, e.g. evtol_vpm's reference.yaml) so the strip lift (and with lift+roll the rolling moment) match, "
    "and writes the table an aircraft file names under interference.correction. The aircraft file supplies the "
    "slipstream parameters (interference.slipstream).";

constexpr const char* kFooter =
    "Exit codes: 0 written, 1 bad input or a failed fit (the message says which), 2 bad arguments.";

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  std::string reference, aircraft, out, targets = "lift";
  cli::App app("evtol_fit_correction", kDescription, kFooter);
  app.add_option("--reference", reference, "the slipstream reference (evtol_vpm's reference.yaml)")
      ->required()
      ->type_name("REF.yaml");
  app.add_option("--aircraft", aircraft, "the aircraft file (its interference.slipstream)")
      ->required()
      ->type_name("AIRCRAFT.yaml");
  app.add_option("--out", out, "the correction table to write")->required()->type_name("TABLE.yaml");
  app.add_option("--targets", targets,
                 "lift (default, the paper's procedure: one factor per state scales the whole distribution so the "
                 "strip lift matches) or lift+roll (separate axial and tangential factors match the lift and the "
                 "rolling moment; correction_fit.h says when that is meaningful)")
      ->check(cli::one_of({"lift", "lift+roll"}))
      ->type_name("lift|lift+roll");
  app.parse_or_exit(argc, argv);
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
