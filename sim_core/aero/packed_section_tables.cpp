#include "sim_core/aero/packed_section_tables.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evtol {
namespace {

std::vector<double> merged_levels(const std::vector<const AirfoilTable*>& tables,
                                  const std::vector<double>& (AirfoilTable::*levels)() const) {
  std::vector<double> all;
  for (const AirfoilTable* t : tables) all.insert(all.end(), (t->*levels)().begin(), (t->*levels)().end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

}  // namespace

PackedSectionTables::PackedSectionTables(const std::vector<const AirfoilTable*>& tables)
    : table_count_(static_cast<int>(tables.size())) {
  if (tables.empty()) throw std::invalid_argument("packed section tables: no tables");
  n_alpha_ = tables.front()->alpha_count();
  for (const AirfoilTable* t : tables) {
    if (t->alpha_count() != n_alpha_) {
      throw std::invalid_argument(tables.front()->name() + " / " + t->name() + ": alpha grids differ");
    }
  }
  machs_ = merged_levels(tables, &AirfoilTable::machs);
  reynolds_ = merged_levels(tables, &AirfoilTable::reynolds);
  for (std::size_t m = 1; m < machs_.size(); ++m) inv_dmach_.push_back(1.0 / (machs_[m] - machs_[m - 1]));
  for (double re : reynolds_) inv_sqrt_re_.push_back(1.0 / std::sqrt(re));
  for (std::size_t r = 1; r < reynolds_.size(); ++r) inv_ds_.push_back(1.0 / (inv_sqrt_re_[r] - inv_sqrt_re_[r - 1]));
  data_.reserve(static_cast<std::size_t>(kNodeDoubles * table_stride() * table_count_ + 1));
  for (const AirfoilTable* t : tables) {
    for (double re : reynolds_) {
      for (double mach : machs_) {
        for (int i = 0; i < n_alpha_; ++i) {
          const SectionCoefficients c = t->at_grid_angle(i, mach, re);
          const SectionCoefficients next = i + 1 < n_alpha_ ? t->at_grid_angle(i + 1, mach, re) : c;
          data_.insert(data_.end(), {c.cl, c.cd, c.cm, next.cl - c.cl, next.cd - c.cd, next.cm - c.cm});
        }
      }
    }
  }
  data_.push_back(0.0);  // the spare double (header)
}

}  // namespace evtol
