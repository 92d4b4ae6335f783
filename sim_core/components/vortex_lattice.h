#pragma once
// Vortex-lattice lifting surfaces (paper 3.2): horseshoe vortices on N spanwise x M
// chordwise panels per surface half, all surfaces of the aircraft in one lattice so
// that downstream surfaces feel the upstream ones' downwash. Bound vortex on the
// panel's quarter-chord line, control point at its three-quarter chord (Katz &
// Plotkin, Low-Speed Aerodynamics, 2nd ed., 12.3), trailing legs to infinity
// downstream along -x_body (the usual fixed-wake approximation of a linear VLM).
//
// Control surfaces (ailerons, ruddervators, flaps) are the panels they cover, the
// last chordwise row (paper 3.2/5.1: "the second row includes the vortex lattices
// where the ailerons are located"). A deflection delta (trailing edge down
// positive) rotates those panels' normals about their bound-vortex axis l:
//   n(delta) = cos(delta) n0 + sin(delta) (l x n0).
// So a deflected row of the influence matrix is cos(delta) A0_i + sin(delta) B_i
// with B_ij = (l_i x n0_i) . w_ij, exactly. Instead of a grid of precomputed
// inverses over all deflection combinations (the paper's approach, which explodes
// with four or more independent surfaces) the solve uses the Woodbury identity
// with A0^-1 and the k x k matrix G = B_S A0^-1 E_S precomputed (S: the k control
// panels):
//   Gamma = y - H z,  y = A0^-1 r,  H = A0^-1 E_S,
//   (diag(cos d) + diag(sin d) G) z = (cos d - 1) r_S + sin d (B_S y),
// exact for every combination of deflections (no interpolation error) and
// O(n^2 + k^3) per evaluation instead of O(n^3).
//
// Cost per evaluation (what the step loop pays), all exact rearrangements:
// - The right-hand side is linear in the body motion q = (V, omega):
//   r_i = -(V - omega x p_i) . n_i - u_ext,i . n_i = N6_i q + r_ext,i, so
//   y = P6 q + A0^-1 r_ext with P6 = A0^-1 N6 (n x 6) precomputed. The interference
//   model holds the external field over a 5 ms step, so A0^-1 r_ext (and what the
//   other matrices make of it) is computed once per step and kept in the
//   workspace, keyed by r_ext itself (recomputed whenever any entry differs).
// - Kutta-Joukowski takes v x l_i, so of the induced velocity at a bound midpoint
//   only the two components normal to the vortex count: along n0_i and
//   m_i = l_i x n0_i (W_n, W_m; not three Cartesian ones). Their products with P6
//   and H are precomputed too; the strip correction adds W[:, j] (s - 1) Gamma_j for
//   the strips it scales, in the rows of the strips that still carry a lattice force
//   (under weight 1 of plain strip theory, below): in the hover 18 of the paper wing's 80
//   strips, on the ground 30.
// - The capacitance matrix depends on the deflections only; its factorisation, and
//   what it makes of the q-part (n x 6 again) are kept while they stay the same (the
//   controls are held over a frame).
// So an evaluation costs O(6 n) plus the strips; O(6 k n) when the deflections
// change and O(n^2) when the external field does (once per frame or step).
//
// Reads: air velocity relative to the body origin (body axes), body rates,
// density, a deflection per control surface, and an external velocity per control
// point (the interference hook, body axes). Writes: circulations, force and moment
// (about the body origin) by Kutta-Joukowski at each bound-vortex midpoint with the
// local velocity (free stream, rotation, external field, and every other vortex).
// Section aerodynamics (when the surface has an airfoil table): the lattice is flat
// and laid on the section's zero-lift line (incidence - alpha0 of the table), and
// after the solve each spanwise strip's lift is limited by the section's lift
// envelope ("alpha-limited" strip correction, one pass, no iteration):
//   alpha_e = cl_pot / (2 pi),  cl_pot = 2 sum(Gamma_strip) / (|U| c),
//   envelope(alpha) = CLmax up to the section's stall angle, the table beyond it
//   (CLmin and the table on the negative side), from the lowest-Mach table;
//   Gamma_strip *= envelope(alpha0 + alpha_e) / cl_pot where |cl_pot| exceeds it.
// With the zero-lift line this brings camber and stall into the lattice; below
// stall the lattice keeps its own (thin-airfoil) lift slope, because XFOIL's
// free-transition polars are not linear inside the low-drag bucket and importing
// that slope made the linear range worse against the 3-D tests (Weber-Brebner -6 %
// at 2 deg, PROWIM +11 %). The forces and the downwash at the
// other panels then use the limited circulations. Profile drag per strip,
// q c w cd(alpha0 + alpha_e, M), acts along the strip's onset flow. Limits: the
// induced angle is not re-solved after scaling (a decambering iteration would), and
// a deflected control's effect on the section's own stall is not modelled.
// Beyond the attached range (the strip's geometric angle from its onset flow past
// the section's stall angle, up to reverse flow), the strip's force blends over
// 10 deg into plain strip theory, q c w (cl e_lift + cd e_drag) at that angle from
// the full-circle table, because the linear lattice with its fixed wake has no
// meaning there (a wing in vertical climb or flying backwards). A strip wholly in
// strip theory carries f_strip at its first bound-vortex midpoint and no lattice force
// (its circulation still induces at the other strips).

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include <memory>

#include "sim_core/aero/airfoil_table.h"
#include "sim_core/math/frames.h"

namespace evtol {

struct ControlSurfaceParams {
  std::string name;
  double span_from = 0.0, span_to = 1.0;  // fraction of the half span, root to tip
  enum class Side { kBoth, kLeft, kRight } side = Side::kBoth;
};

struct LiftingSurfaceParams {
  std::string name;
  double span_m = 0.0;           // tip to tip for a symmetric surface, root to tip otherwise
  double root_chord_m = 0.0;
  double taper = 1.0;            // tip chord / root chord (trapezoidal)
  bool elliptic = false;         // chord c_r sqrt(1 - eta^2) instead (taper unused)
  double sweep_quarter_chord_rad = 0.0;  // positive swept back
  double dihedral_rad = 0.0;     // positive tips up
  double incidence_rad = 0.0;    // root, leading edge up
  double tip_twist_rad = 0.0;    // added linearly to the tip, leading edge up
  Vec3 root_quarter_chord_body_m = Vec3::Zero();
  bool symmetric = true;         // two mirrored halves (right half given)
  int panels_spanwise = 0;       // per half
  int panels_chordwise = 0;
  double control_chord_fraction = 0.0;  // chord of the last row when controls exist
  std::vector<ControlSurfaceParams> controls;
  // Section polar for the strip correction; null = pure potential lattice (tests).
  std::shared_ptr<const AirfoilTable> airfoil;
};

struct VortexPanel {
  Vec3 a, b;          // bound vortex ends; a -> b is the vortex direction l
  Vec3 control_point;
  Vec3 normal;        // undeflected, toward the lifting side
  Vec3 normal_rate;   // l x normal: d normal / d delta
  int surface = 0;
  int strip = 0;      // spanwise strip index within the lattice
  int control = -1;   // index of the control surface, -1 none
  double chord_m = 0.0;      // local chord of the strip
  double strip_width_m = 0.0;
};

struct VortexLatticeInput {
  Vec3 vel_air_body_mps = Vec3::Zero();  // air relative to the body origin, body axes
  Vec3 omega_body_radps = Vec3::Zero();
  double density_kgpm3 = 0.0;
  double speed_of_sound_mps = 340.294;  // for the section tables' Mach number
  std::span<const double> deflection_rad;            // one per control surface
  std::span<const Vec3> vel_external_body_mps;       // one per panel, or empty
  // A linear wind over the wing (turbulence's gradient, environment/airframe_turbulence.h):
  // the air at panel i moves by G p_i more, p_i its control point, as an external velocity
  // G p_i would move it. Its part of the right-hand side is linear in G's nine entries, so
  // it is solved through nine precomputed columns (A0^-1 R9, and the induced velocities of
  // those) instead of the n x n external part: O(9 n) per evaluation, not O(n^2).
  Mat3 wind_gradient_body_per_s = Mat3::Zero();
};

struct VortexLatticeOutput {
  Eigen::VectorXd gamma;       // circulation per panel, m^2/s
  Vec3 force_body_n = Vec3::Zero();
  Vec3 moment_body_nm = Vec3::Zero();  // about the body origin
  Vec3 profile_force_body_n = Vec3::Zero();  // the section profile drag part of force_body_n
  std::vector<Vec3> panel_force_body_n;   // lift and induced drag, after the strip correction
  std::vector<double> strip_alpha_e_rad;  // effective angle from the zero-lift line, per strip
};

struct SectionStall {
  double cl_max = 1e9, alpha_max_rad = 1e9;     // no airfoil: no limit
  double cl_min = -1e9, alpha_min_rad = -1e9;
};

struct VortexStrip {
  int first_panel = 0, panel_count = 0;
  int surface = 0;
  double chord_m = 0.0, width_m = 0.0;
  Vec3 span_axis, normal, chord_dir;  // bound-vortex direction, zero-lift-line normal and chord
};

class VortexLattice {
 public:
  explicit VortexLattice(const std::vector<LiftingSurfaceParams>& surfaces);

  int panel_count() const { return static_cast<int>(panels_.size()); }
  int control_count() const { return static_cast<int>(control_names_.size()); }
  const std::vector<VortexPanel>& panels() const { return panels_; }
  const std::vector<VortexStrip>& strips() const { return strips_; }
  double zero_lift_alpha_rad(int surface) const { return alpha0_[static_cast<std::size_t>(surface)]; }
  const std::vector<std::string>& control_names() const { return control_names_; }
  double reference_area_m2(int surface) const { return areas_[static_cast<std::size_t>(surface)]; }

  // Sized output and scratch for this lattice (allocate once, reuse every step).
  VortexLatticeOutput make_output() const;
  // A strip's onset flow (at its first bound-vortex midpoint), the part in its
  // section plane and its weight of plain strip theory.
  struct StripFlow {
    Vec3 u_full = Vec3::Zero(), u_plane = Vec3::Zero();
    double speed = 0.0, mach = 0.0, alpha_rad = 0.0, weight = 0.0;
  };
  struct Workspace {
    Eigen::VectorXd y, vy, z, v_n, v_m;
    Eigen::Matrix<double, 6, 1> q;
    // Kept from the last evaluation: the external field's part (valid_external
    // false until the first), and the capacitance factorisation for `deflections`.
    bool valid_external = false;
    Eigen::VectorXd r_ext, y_ext, v_n_ext, v_m_ext, bs_ext;
    bool valid_capacitance = false;
    Eigen::VectorXd deflections, sin_d;
    Eigen::MatrixXd capacitance;  // C (header); on the AVX2 path its LU factors in place
    Eigen::Matrix<double, Eigen::Dynamic, 6> s_d6, z6, y6, v_n6, v_m6;  // with the deflections
    Eigen::VectorXd y_ext_d, v_n_ext_d, v_m_ext_d;                 // and the external field
    Eigen::VectorXd y_ext_g, v_n_ext_g, v_m_ext_g, bs_ext_g;       // the external part with the gradient's
    bool ext_d_valid = false;   // y_ext_d etc. are for the kept external field (r_ext)
    bool ext_d_graded = false;  // and hold a gradient's part
    std::vector<StripFlow> strip_flow;
    Eigen::VectorXi scaled_panels;  // panels whose strip the section correction scaled
    Eigen::VectorXi external_columns;  // panels the external field reaches (r_ext != 0)
    Eigen::VectorXd dgamma;         // their circulation change (zero elsewhere)
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // the capacitance's factors on Eigen's path
    std::vector<int> lu_pivots;               // on the AVX2 path (factored in `capacitance`)
    bool capacitance_avx2 = false;            // which path factored it
    // The AVX2 Kutta-Joukowski loop's per-panel input: 1 where the panel's strip is (partly)
    // in the lattice, else 0; the external velocity with the gradient's part (graded only).
    std::vector<double> kj_live;
    std::vector<Vec3> kj_external;
  };
  Workspace make_workspace() const;

  // Const and, with a workspace and output from the make_ functions, free of heap
  // allocation (checked in tests/unit/no_allocation_test.cpp).
  void evaluate(const VortexLatticeInput& in, Workspace& ws, VortexLatticeOutput& out) const;

  // The lattice's dense work: the stalled-strip correction's products, the deflection
  // update's (its products and the capacitance's LU and solves), the external field's part,
  // the q-parts, the ground image's lines and the Kutta-Joukowski loads: AVX2
  // (lattice_columns.h; the default where the CPU has AVX2 and FMA) or Eigen's products and
  // the scalar loops (the reference; the benchmarks and tests compare them).
  // Asking for AVX2 where the CPU lacks it throws std::invalid_argument.
  void use_avx2_products(bool on);
  bool avx2_products() const { return avx2_products_; }

  // Unit-circulation horseshoe velocity of panel j at point p (Biot-Savart).
  Vec3 horseshoe_velocity(int j, const Vec3& p) const;

  // Ground effect (ground_effect.h, wing: image): writes to out[i] (one per panel, body
  // axes) `weight` times the velocity that the lattice's mirror image about the ground
  // plane induces at panel i, for circulations `gamma`. The plane holds the points p
  // with n_down_body . p = height_m (n_down_body the unit downward vertical in body
  // axes, height_m the body origin's height above it). The image of a vortex line is the
  // mirrored line with the circulation reversed (so the velocity normal to the plane
  // cancels on it). As a lifting line: each strip's total circulation as one horseshoe on
  // its first bound vortex, of whose image only the trailing legs are taken (their
  // upwash is the induced-drag and lift effect of Wieselsberger's theory; the image's
  // bound vortex adds a streamwise velocity of order CL c / (8 pi h) of the free stream,
  // about 1 % of the lift at the paper wing's height on the gear, and cost half the work),
  // legs shared by neighbouring strips merged into one of the net strength, read at each
  // strip's first bound-vortex midpoint and given to every panel of the strip (tangency
  // and Kutta-Joukowski alike): (strips + halves) x strips semi-infinite lines, no
  // allocation. Read at the control points instead, the image put its chordwise gradient
  // into the Kutta-Joukowski force at the bound vortex (a spurious thrust at h/c below 1).
  void ground_image_velocities(const Eigen::VectorXd& gamma, const Vec3& n_down_body, double height_m,
                               double weight, std::span<Vec3> out) const;

 private:
  using Matrix6 = Eigen::Matrix<double, Eigen::Dynamic, 6>;
  StripFlow strip_flow(const VortexStrip& st, const Vec3& u_full, double speed_of_sound_mps) const;
  void q_parts(const Matrix6& y6, const Matrix6& v_n6, const Matrix6& v_m6, const Eigen::VectorXd& y_ext,
               const Eigen::VectorXd& v_n_ext, const Eigen::VectorXd& v_m_ext, Workspace& ws) const;

  std::vector<VortexPanel> panels_;
  // Per panel: its bound vortex's midpoint (a + b) / 2 and vector b - a; and by component
  // (kutta_joukowski_avx2's arrays, padded to a multiple of four): m, l, the normal, its rate.
  std::vector<Vec3> bound_mid_, bound_vector_;
  std::vector<double> bound_components_[12];
  std::vector<VortexStrip> strips_;
  // Where the ground image is read: each strip's first bound midpoint, by component, padded
  // to a multiple of four.
  std::vector<double> image_x_, image_y_, image_z_;
  struct TrailingNode {  // a trailing leg's start, shared by at most two strips' horseshoes
    Vec3 point;
    int strip[2];
    double sign[2];
    int count;
  };
  std::vector<TrailingNode> trailing_nodes_;
  std::vector<std::shared_ptr<const AirfoilTable>> airfoils_;  // per surface (may be null)
  std::vector<double> alpha0_;                                 // per surface
  std::vector<std::vector<SectionStall>> stall_;               // per surface, per Mach table
  std::vector<std::string> control_names_;
  std::vector<double> areas_;
  std::vector<int> control_rows_;  // S: panel indices of control panels
  std::vector<int> column_index_;  // 0, 1, ..., max(n, 6) - 1: "all columns" for the AVX2 kernels
  bool avx2_products_ = false;
  Eigen::MatrixXd a0_inv_;         // n x n
  Eigen::Matrix<double, Eigen::Dynamic, 6> p6_;  // A0^-1 N6
  Eigen::MatrixXd b_s_;            // k x n
  Eigen::Matrix<double, Eigen::Dynamic, 6> bs_p6_;  // B_S P6, k x 6
  Eigen::Matrix<double, Eigen::Dynamic, 6> d6_;     // B_S P6 - M6, k x 6
  Eigen::MatrixXd h_;              // n x k = A0^-1 E_S
  Eigen::MatrixXd g_;              // k x k = B_S A0^-1 E_S
  // Induced velocity at the bound midpoints per unit gamma, along n0_i and m_i,
  // and their products with P6 and H.
  Eigen::MatrixXd w_n_, w_m_;
  Eigen::Matrix<double, Eigen::Dynamic, 6> w_n_p6_, w_m_p6_;
  Eigen::MatrixXd w_n_h_, w_m_h_;
  // The gradient's nine right-hand sides (column 3 a + b: -n_i,a p_i,b) solved, and their
  // induced velocities and control rows: y = Y9 g, v_n = W_n Y9 g, ... (g = G row-major).
  Eigen::Matrix<double, Eigen::Dynamic, 9> y9_, w_n_y9_, w_m_y9_, bs_y9_;
};

}  // namespace evtol
