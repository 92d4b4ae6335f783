#pragma once
// 2-D section coefficients CL, CD, CM versus angle of attack over the full circle
// [-180, 180] deg, at one or more Mach numbers and one or more Reynolds numbers.
//
// Built once from measured or computed polars (which cover only the attached and
// near-stall range) by extending each table to +-180 deg with the post-stall
// model of post_stall.h, then resampling on a uniform alpha grid. Lookup is then an
// index computation and linear interpolations (alpha, Mach, Reynolds): O(1), no
// allocation, noexcept, and defined for every finite alpha (wrapped to [-pi, pi)).
// The tables form a grid: every Reynolds number has the same Mach numbers. Between
// Reynolds numbers the coefficients are linear in Re^-1/2 (a laminar boundary layer's
// friction drag is: Blasius), so cd between two levels follows the laminar trend.
// Mach and Reynolds outside the tabulated range are clamped to the nearest table
// (documented in config/airfoils/PROVENANCE.md per airfoil).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim_core/math/units.h"

namespace evtol {

struct SectionCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;  // about the quarter chord, positive nose up
};

// One polar as read from a file: strictly increasing alpha.
struct PolarData {
  double mach = 0.0;
  double reynolds = 0.0;
  std::vector<double> alpha_rad, cl, cd, cm;
};

struct PostStallParams {
  double aspect_ratio = 0.0;  // Viterna: CDmax = 1.11 + 0.018 AR
};

class AirfoilTable {
 public:
  static constexpr double kGridStep_rad = 0.25 * kRadPerDeg;

  // Throws std::invalid_argument if a polar is malformed (the loader reports
  // file and key before this is reached).
  AirfoilTable(std::string name, const std::vector<PolarData>& polars,
               const PostStallParams& post_stall);

  // At a Reynolds number (a NaN or non-positive one takes the highest table).
  SectionCoefficients lookup(double alpha_rad, double mach, double reynolds) const noexcept;
  // At the table's own Reynolds number: for single-Reynolds tables (the lifting
  // surfaces'); a multi-Reynolds table answers at its highest.
  SectionCoefficients lookup(double alpha_rad, double mach) const noexcept {
    return lookup(alpha_rad, mach, 0.0);
  }

  // The linear blend (1 - t) a + t b of two sections as one table: on the union of
  // their Mach and Reynolds grids (each section's interpolation and end clamping are
  // piecewise linear, so they are exact on the finer grid), the same alpha grid.
  // lookup() of the result equals the blend of the two lookups to rounding, at the
  // cost of one (the blade elements between two stations use it).
  static AirfoilTable blended(const AirfoilTable& a, const AirfoilTable& b, double t);

  const std::string& name() const { return name_; }
  const std::vector<double>& machs() const { return machs_; }
  const std::vector<double>& reynolds() const { return reynolds_; }
  // The alpha grid: alpha_count() angles -pi + i kGridStep_rad, i = 0 .. alpha_count() - 1.
  int alpha_count() const { return n_alpha_; }
  // The coefficients at grid angle i (0 <= i < alpha_count()), interpolated and clamped in
  // Mach and Reynolds as lookup() does (packed_section_tables.h resamples with it).
  SectionCoefficients at_grid_angle(int i, double mach, double reynolds) const noexcept {
    return at_grid(i, mach, reynolds);
  }

 private:
  AirfoilTable() = default;
  static SectionCoefficients lerp(const SectionCoefficients& a, const SectionCoefficients& b, double t) noexcept {
    return {a.cl + t * (b.cl - a.cl), a.cd + t * (b.cd - a.cd), a.cm + t * (b.cm - a.cm)};
  }
  // Linear in Mach between the tables at(m), clamped to the first and last.
  template <class At>
  SectionCoefficients interpolate_mach(double mach, const At& at) const noexcept {
    const int nm = static_cast<int>(machs_.size());
    if (nm == 1 || mach <= machs_.front()) return at(0);
    if (mach >= machs_.back()) return at(nm - 1);
    int m = 0;
    while (m < nm - 2 && mach > machs_[static_cast<std::size_t>(m + 1)]) ++m;
    return lerp(at(m), at(m + 1), (mach - machs_[static_cast<std::size_t>(m)]) * inv_dmach_[static_cast<std::size_t>(m)]);
  }
  // Linear in Re^-1/2 between the Reynolds levels at(r), clamped to the first and last.
  template <class At>
  SectionCoefficients interpolate_reynolds(double reynolds, const At& at) const noexcept {
    const int nr = static_cast<int>(reynolds_.size());
    if (nr == 1 || !(reynolds > 0.0)) return at(nr - 1);
    if (reynolds <= reynolds_.front()) return at(0);
    if (reynolds >= reynolds_.back()) return at(nr - 1);
    int r = 0;
    while (r < nr - 2 && reynolds > reynolds_[static_cast<std::size_t>(r + 1)]) ++r;
    const double s = 1.0 / std::sqrt(reynolds);
    return lerp(at(r), at(r + 1), (s - inv_sqrt_re_[static_cast<std::size_t>(r)]) * inv_ds_[static_cast<std::size_t>(r)]);
  }
  std::size_t offset(int r, int m) const noexcept {
    return static_cast<std::size_t>((r * static_cast<int>(machs_.size()) + m) * n_alpha_);
  }
  // The coefficients at grid angle i, interpolated (and clamped) in Mach and Reynolds.
  SectionCoefficients at_grid(int i, double mach, double reynolds) const noexcept {
    return interpolate_reynolds(reynolds, [&](int r) {
      return interpolate_mach(mach, [&](int m) { return grid_[offset(r, m) + static_cast<std::size_t>(i)]; });
    });
  }
  void set_reynolds_levels(std::vector<double> levels);

  std::string name_;
  std::vector<double> machs_;
  std::vector<double> inv_dmach_;  // 1 / (mach[m+1] - mach[m])
  std::vector<double> reynolds_;     // increasing
  std::vector<double> inv_sqrt_re_;  // Re^-1/2 of each level
  std::vector<double> inv_ds_;       // 1 / (Re[r+1]^-1/2 - Re[r]^-1/2)
  int n_alpha_ = 0;
  // Grid-major storage: [reynolds][mach][alpha] for each coefficient.
  std::vector<SectionCoefficients> grid_;
};

// Inline: the blade-element loop calls it for every element.
inline SectionCoefficients AirfoilTable::lookup(double alpha_rad, double mach, double reynolds) const noexcept {
  // Wrap to [-pi, pi): the table is periodic. Nearly every call is already inside.
  double a = alpha_rad;
  if (a < -kPi || a >= kPi) {
    // Within one turn of the range (reversed flow: alpha0 added to an angle near +-pi) one
    // subtraction gives std::remainder's result exactly (Sterbenz's lemma: |a| is within
    // [pi, 4 pi], so a -+ 2 pi is exact), for a few instructions instead of the library call.
    if (a >= kPi && a < 3.0 * kPi) {
      a -= 2.0 * kPi;
    } else if (a < -kPi && a > -3.0 * kPi) {
      a += 2.0 * kPi;
    } else {
      a = std::remainder(alpha_rad, 2.0 * kPi);
      if (a >= kPi) a -= 2.0 * kPi;
    }
  }
  // One alpha index for all Mach tables (they share the grid). Clamp before the
  // cast: a NaN or huge value must not reach static_cast<int>.
  double u = (a + kPi) / kGridStep_rad;
  if (!(u >= 0.0)) u = 0.0;
  u = std::min(u, static_cast<double>(n_alpha_ - 1));
  const int i = std::min(static_cast<int>(u), n_alpha_ - 2);
  const double t = u - i;
  return interpolate_reynolds(reynolds, [&](int r) {
    return interpolate_mach(mach, [&](int m) {
      const std::size_t o = offset(r, m) + static_cast<std::size_t>(i);
      return lerp(grid_[o], grid_[o + 1], t);
    });
  });
}

}  // namespace evtol
