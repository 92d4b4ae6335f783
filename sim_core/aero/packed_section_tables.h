#pragma once
// A rotor's section tables on one (Reynolds, Mach, alpha) grid, for the vectorised blade
// loop (components/blade_row.h): one lookup is then the same index arithmetic for every
// element, only the table's offset differs.
//
// The grid is the union of the tables' Reynolds and Mach levels (AirfoilTable's alpha grid
// is common to all). Each table's lookup is piecewise (tri)linear on its own grid with its
// ends clamped, so its values at the union's nodes, interpolated on the union grid, are the
// same function: the packed lookup equals AirfoilTable::lookup to rounding
// (tests/unit/blade_row_test.cpp). Storage: per node cl, cd, cm and their differences to the
// next alpha node (zero at the last), six doubles, [table][reynolds][mach][alpha], one spare
// double at the end so that four doubles may be loaded from the last node's differences.
// With the differences stored, the interpolation along alpha is one fused multiply-add,
// v + t d, the same double as a + t (b - a) computed at the lookup.

#include <cstddef>
#include <memory>
#include <vector>

#include "sim_core/aero/airfoil_table.h"

namespace evtol {

class PackedSectionTables {
 public:
  PackedSectionTables() = default;
  // Throws std::invalid_argument when the tables' alpha grids differ.
  explicit PackedSectionTables(const std::vector<const AirfoilTable*>& tables);

  int table_count() const { return table_count_; }
  int alpha_count() const { return n_alpha_; }
  const std::vector<double>& machs() const { return machs_; }
  const std::vector<double>& inv_dmach() const { return inv_dmach_; }  // 1 / (M[m+1] - M[m])
  const std::vector<double>& reynolds() const { return reynolds_; }
  const std::vector<double>& inv_sqrt_re() const { return inv_sqrt_re_; }  // Re^-1/2 per level
  const std::vector<double>& inv_ds() const { return inv_ds_; }  // 1 / (s[r+1] - s[r])
  // Nodes from one table's start to the next.
  std::ptrdiff_t table_stride() const { return static_cast<std::ptrdiff_t>(reynolds_.size() * machs_.size()) * n_alpha_; }
  static constexpr int kNodeDoubles = 6;
  // The first double of node n (cl, cd, cm, then their differences dcl, dcd, dcm).
  const double* node(std::ptrdiff_t n) const { return data_.data() + kNodeDoubles * n; }

 private:
  int table_count_ = 0;
  int n_alpha_ = 0;
  std::vector<double> machs_, inv_dmach_, reynolds_, inv_sqrt_re_, inv_ds_;
  std::vector<double> data_;
};

}  // namespace evtol
