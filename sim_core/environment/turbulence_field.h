#pragma once
// A frozen turbulence field: MIL-F-8785C's turbulence drawn once in space, carried with
// the mean wind (Taylor's hypothesis), sampled wherever a component is: each blade element,
// each lattice control point, the centre of gravity. Where the point model
// (airframe_turbulence.h) gives the wind at the centre of gravity and its gradient, this
// resolves eddies down to a few cells across the airframe, so a blade sweeping through
// them sees rotationally sampled turbulence (Connell 1982, "The spectrum of wind speed
// fluctuations encountered by a rotating blade of a wind energy conversion system").
//
// The field (box axes: x along the mean wind's direction, z down, y = z x x: 8785C's
// low-altitude axes, u along the mean wind and w vertical):
//   u_i(x) = U_i(x) + l_i(x_1)
// U: a periodic box of cells[0] x cells[1] x cells[2] cells of spacing_m, drawn by inverse
// FFT from the spectrum tensor of isotropic_spectrum.h (Mann 1998, "Wind field simulation",
// Prob. Eng. Mech. 13: the method, the cell-integrated spectrum; without his shear
// distortion): each Fourier mode k carries a complex normal vector xi projected across k
// (P = I - k k^T / k^2, so the field is divergence-free where the three lengths agree) and,
// per component, the variance of the spectrum integrated over its cell of wavenumbers
// (Gauss-Legendre across k_1, midpoint along it), not its value at the centre: the
// coarse lateral cells of a box narrower than L hold the right energy.
// l: the modes of the lateral cell at k_2 = k_3 = 0, uniform across the box: a line of
// line_cells along x (much longer than the box), so scales far beyond the box's length
// are in the field too; its modes are the central cell's integral of the tensor, by polar
// quadrature (the integrand peaks at |k_perp| ~ k_1 and 1/L).
// Component i uses its own 8785C length and intensity: at low altitude L_u = L_v != L_w,
// and the box is then divergence-free only approximately; each component's spectrum along
// any line through the field is still 8785C's (isotropic in space per component).
//
// Resolution: wavenumbers up to pi / spacing_m along each axis (Nyquist); the trilinear
// read attenuates near it (a mode of wavenumber k keeps 1 - (1 - cos k d) / 3 of its
// variance per axis, on average over the read point: 2/3 at 4 cells a wavelength, 1/3 at
// Nyquist). The part of each
// component's variance the grid holds is represented_fraction(), the part a read sees
// read_fraction(); what is missing is the spectrum beyond Nyquist (subgrid) and the
// interpolation's loss, none of it silently rescaled.
//
// Height: the field is drawn with the scales of one height (TurbulenceFieldParams::scales,
// usually mil_f_8785c_scales at a reference height); the view scales each component's
// intensity by the ratio of 8785C's intensity at the sampling aircraft's height to the
// reference's, the lengths stay the reference's.
//
// Generation costs O(N log N) for N cells (0.8 s for 2^20 cells on this machine) and
// 16 N bytes while drawing; the field keeps 12 N + 12 line_cells bytes. A read is a
// trilinear interpolation of three floats plus a linear one on the line.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim_core/environment/turbulence_scales.h"
#include "sim_core/math/frames.h"

namespace evtol {

struct TurbulenceFieldParams {
  TurbulenceForm form = TurbulenceForm::kVonKarman;
  TurbulenceScales scales;                  // lengths and intensities the field is drawn with
  std::array<int, 3> cells = {1024, 32, 32};  // box, along x, y, z: each even and >= 4
  double spacing_m = 1.0;                   // 0.01..1000 m, the same along each axis
  int line_cells = 1 << 18;                 // the uniform line along x: even, >= cells[0]
  std::uint64_t seed = 0;
};

// The grid a scenario asks for (the scales come from its level at reference_height_m).
struct TurbulenceFieldGrid {
  double reference_height_m = 0.0;             // > 0
  std::array<int, 3> cells = {1024, 32, 32};
  double spacing_m = 1.0;
  int line_cells = 1 << 18;
  bool operator==(const TurbulenceFieldGrid&) const = default;
};

// Throws std::invalid_argument as the constructor below would, without drawing anything.
void check_turbulence_field_params(const TurbulenceFieldParams& p);

class FrozenTurbulenceField {
 public:
  // Draws the field. Throws std::invalid_argument naming the parameter (a count odd, < 4,
  // or the box over 2^24 cells, the line over 2^22, a spacing out of range, a length not
  // positive or an intensity negative or not finite).
  explicit FrozenTurbulenceField(const TurbulenceFieldParams& p);

  // The turbulence velocity (u, v, w), m/s, at a point in box axes (m; any point: the
  // field is periodic).
  Vec3 velocity_box_mps(const Vec3& pos_box_m) const;

  // Sum of the drawn modes' variances over 8785C's sigma^2, per component: the part of the
  // spectrum the grid holds (from the spectrum, not the realisation).
  const Vec3& represented_fraction() const { return represented_; }
  // The same as a read at a random point sees it: each mode's variance times the
  // trilinear interpolation's mean gain (1 - (1 - cos k_i d) / 3 per axis), the loss near
  // the grid's Nyquist wavenumber.
  const Vec3& read_fraction() const { return read_; }
  const TurbulenceFieldParams& params() const { return p_; }

 private:
  TurbulenceFieldParams p_;
  std::vector<float> box_;   // (ix * ny + iy) * nz + iz, three components each
  std::vector<float> line_;  // ix, three components each
  Vec3 represented_ = Vec3::Zero(), read_ = Vec3::Zero();
};

// How the simulation reads a field at one moment (aircraft.h, Environment): the air has
// moved by air_displacement_ned_m since the start; R_box_ned turns NED into box axes;
// intensity_scale multiplies each box component (the height's intensity over the
// reference's). reference_wind_ned_mps is the field at the step's reference point (the
// centre of gravity at the step's start), already in the environment's wind, so a
// component adds wind(p) - reference.
struct TurbulenceFieldView {
  std::shared_ptr<const FrozenTurbulenceField> field;
  Vec3 air_displacement_ned_m = Vec3::Zero();
  Mat3 R_box_ned = Mat3::Identity();
  Vec3 intensity_scale = Vec3::Ones();
  Vec3 reference_wind_ned_mps = Vec3::Zero();

  explicit operator bool() const { return field != nullptr; }
  Vec3 wind_ned_mps(const Vec3& pos_ned_m) const;
  Vec3 relative_wind_ned_mps(const Vec3& pos_ned_m) const { return wind_ned_mps(pos_ned_m) - reference_wind_ned_mps; }
};

}  // namespace evtol
