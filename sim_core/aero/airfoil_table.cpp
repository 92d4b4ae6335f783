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
      r.grid_.push_back(lerp(a.at_grid(i, mach), b.at_grid(i, mach), t));
    }
  }
  return r;
}

}  // namespace evtol
