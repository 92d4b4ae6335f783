#include "sim_core/aero/airfoil_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_core/aero/post_stall.h"
#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol {

AirfoilTable::AirfoilTable(std::string name, const std::vector<PolarData>& polars,
                           const PostStallParams& post_stall)
    : name_(std::move(name)) {
  if (polars.empty()) throw std::invalid_argument(name_ + ": no polar tables");
  if (!(post_stall.aspect_ratio > 0.0)) {
    throw std::invalid_argument(name_ + ": post-stall aspect ratio must be > 0");
  }
  n_alpha_ = static_cast<int>(std::lround(2.0 * kPi / kGridStep_rad)) + 1;
  for (std::size_t m = 0; m < polars.size(); ++m) {
    const PolarData& p = polars[m];
    if (p.alpha_rad.size() < 2 || p.cl.size() != p.alpha_rad.size() ||
        p.cd.size() != p.alpha_rad.size() || p.cm.size() != p.alpha_rad.size()) {
      throw std::invalid_argument(name_ + ": polar columns must have equal length >= 2");
    }
    if (!strictly_increasing(p.alpha_rad)) {
      throw std::invalid_argument(name_ + ": alpha must be strictly increasing");
    }
    if (p.alpha_rad.front() >= 0.0 || p.alpha_rad.back() <= 0.0) {
      throw std::invalid_argument(name_ + ": polar must contain alpha = 0 inside its range");
    }
    if (m > 0 && !(p.mach > polars[m - 1].mach)) {
      throw std::invalid_argument(name_ + ": tables must be sorted by increasing Mach");
    }
    if (m > 0) inv_dmach_.push_back(1.0 / (p.mach - polars[m - 1].mach));
    machs_.push_back(p.mach);
    for (int i = 0; i < n_alpha_; ++i) {
      const double a = std::min(-kPi + i * kGridStep_rad, kPi);
      grid_.push_back(extended_coefficients(p, post_stall, a));
    }
  }
}

SectionCoefficients AirfoilTable::at_grid(int i, double mach) const noexcept {
  auto at = [&](int m) { return grid_[static_cast<std::size_t>(m * n_alpha_ + i)]; };
  const int nm = static_cast<int>(machs_.size());
  if (nm == 1 || mach <= machs_.front()) return at(0);
  if (mach >= machs_.back()) return at(nm - 1);
  int m = 0;
  while (m < nm - 2 && mach > machs_[static_cast<std::size_t>(m + 1)]) ++m;
  const double w = (mach - machs_[static_cast<std::size_t>(m)]) * inv_dmach_[static_cast<std::size_t>(m)];
  const SectionCoefficients lo = at(m), hi = at(m + 1);
  return {lo.cl + w * (hi.cl - lo.cl), lo.cd + w * (hi.cd - lo.cd), lo.cm + w * (hi.cm - lo.cm)};
}

AirfoilTable AirfoilTable::blended(const AirfoilTable& a, const AirfoilTable& b, double t) {
  if (a.n_alpha_ != b.n_alpha_) throw std::invalid_argument(a.name_ + " / " + b.name_ + ": alpha grids differ");
  AirfoilTable r;
  r.name_ = a.name_ + "+" + b.name_;
  r.n_alpha_ = a.n_alpha_;
  r.machs_ = a.machs_;
  r.machs_.insert(r.machs_.end(), b.machs_.begin(), b.machs_.end());
  std::sort(r.machs_.begin(), r.machs_.end());
  r.machs_.erase(std::unique(r.machs_.begin(), r.machs_.end()), r.machs_.end());
  for (std::size_t m = 1; m < r.machs_.size(); ++m) r.inv_dmach_.push_back(1.0 / (r.machs_[m] - r.machs_[m - 1]));
  for (double mach : r.machs_) {
    for (int i = 0; i < r.n_alpha_; ++i) {
      const SectionCoefficients ca = a.at_grid(i, mach), cb = b.at_grid(i, mach);
      r.grid_.push_back({ca.cl + t * (cb.cl - ca.cl), ca.cd + t * (cb.cd - ca.cd), ca.cm + t * (cb.cm - ca.cm)});
    }
  }
  return r;
}

}  // namespace evtol
