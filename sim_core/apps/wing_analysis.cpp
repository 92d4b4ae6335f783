#include "sim_core/apps/wing_analysis.h"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "sim_core/config/lifting_surface_config.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/interference/propeller_wing.h"
#include "sim_core/math/units.h"

namespace evtol::app {

std::pair<Table, Table> run_wing_analysis(const WingAnalysisOptions& o) {
  const std::vector<LiftingSurfaceParams> surfaces = load_lifting_surfaces_file(o.config_path, true);
  std::optional<WingPropellers> props;
  if (o.propellers) {
    props = load_wing_propellers(o.config_path);
    if (!props) throw std::runtime_error(o.config_path + ": --propeller on, but the file lists no propellers");
  }
  const VortexLattice vl(surfaces);
  const AtmosphereSample atm = isa(o.altitude_m);
  const LiftingSurfaceParams& ref = surfaces.front();
  const double S = vl.reference_area_m2(0);
  const double lam = ref.taper;
  const double mac = 2.0 / 3.0 * ref.root_chord_m * (1.0 + lam + lam * lam) / (1.0 + lam);
  const double q = 0.5 * atm.density_kgpm3 * o.speed_mps * o.speed_mps;

  Table t, span;
  std::ostringstream os;
  os << "lattice of " << surfaces.size() << " surface(s), " << vl.panel_count()
     << " panels; reference: " << ref.name << ", S " << S << " m^2, MAC " << mac
     << " m; V " << o.speed_mps << " m/s, beta " << o.beta_deg << " deg, ISA " << o.altitude_m << " m";
  t.notes.push_back(os.str());
  t.notes.push_back("CL, CDi, CD = lift, induced drag, total drag (induced + section profile) / (q S) "
                    "in wind axes; Cm = pitching moment about the body origin / (q S MAC), nose up positive");
  if (props) {
    std::ostringstream pn;
    pn << props->units.size() << " propeller(s) on at J " << props->advance_ratio
       << " (their slipstreams at the control points; forces are the wing's only)";
    t.notes.push_back(pn.str());
  }
  t.columns = {"alpha_deg", "CL", "CDi", "Cm", "CD"};
  span.notes.push_back("spanwise cl = l / (q c) of " + ref.name + ", right half, per alpha");
  span.columns = {"eta"};

  auto out = vl.make_output();
  auto ws = vl.make_workspace();
  std::vector<double> zero(static_cast<std::size_t>(vl.control_count()), 0.0);
  const double beta = deg_to_rad(o.beta_deg);
  std::vector<std::vector<double>> span_cols;
  std::vector<double> etas;
  for (double a_deg : o.alpha_deg.values()) {
    const double a = deg_to_rad(a_deg);
    // Body-axis air velocity for angle of attack a and sideslip beta.
    const Vec3 v_body = o.speed_mps * Vec3(std::cos(a) * std::cos(beta), std::sin(beta),
                                           std::sin(a) * std::cos(beta));
    VortexLatticeInput in;
    in.vel_air_body_mps = -v_body;
    in.density_kgpm3 = atm.density_kgpm3;
    in.deflection_rad = zero;
    std::vector<Vec3> ext;
    if (props) {
      ext = propeller_wing_field(vl, *props, -v_body, atm.density_kgpm3, atm.speed_of_sound_mps).velocity_body_mps;
      in.vel_external_body_mps = ext;
    }
    vl.evaluate(in, ws, out);
    const Vec3 e_drag = -v_body.normalized();  // the direction the air moves
    const Vec3 e_lift(std::sin(a), 0.0, -std::cos(a));
    t.rows.push_back({a_deg, out.force_body_n.dot(e_lift) / (q * S),
                      (out.force_body_n - out.profile_force_body_n).dot(e_drag) / (q * S),
                      out.moment_body_nm.y() / (q * S * mac), out.force_body_n.dot(e_drag) / (q * S)});
    std::vector<double> col;
    etas.clear();
    for (int strip = 0; strip < ref.panels_spanwise; ++strip) {
      double lift = 0.0, width = 0.0, chord = 0.0;
      for (int i = 0; i < vl.panel_count(); ++i) {
        const VortexPanel& p = vl.panels()[static_cast<std::size_t>(i)];
        if (p.surface != 0 || p.strip != strip) continue;
        lift += out.panel_force_body_n[static_cast<std::size_t>(i)].dot(e_lift);
        width = p.strip_width_m;
        chord = p.chord_m;
      }
      // Strips are equal in span fraction, the right half's first.
      etas.push_back((strip + 0.5) / ref.panels_spanwise);
      col.push_back(lift / (q * chord * width));
    }
    span_cols.push_back(col);
    std::ostringstream c;
    c << "cl_alpha_" << a_deg;
    span.columns.push_back(c.str());
  }
  for (std::size_t k = 0; k < etas.size(); ++k) {
    std::vector<double> row{etas[k]};
    for (const auto& col : span_cols) row.push_back(col[k]);
    span.rows.push_back(row);
  }
  return {t, span};
}

}  // namespace evtol::app
