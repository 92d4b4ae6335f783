#pragma once
// The blades of a rigid hub, all their elements at once: the vectorised form of the loop in
// Rotor::rigid_blade_loads (rotor.cpp, the reference and the fallback), four elements per
// AVX2 instruction (blade_row_avx2.cpp, compiled for AVX2 and FMA and used only where the
// CPU has them).
//
// The same physics, term for term (rotor.h): along the blade U_T = ut0 + r ut1, U_P = up0 +
// r up1 (plus the annulus's inflow and swirl and the external velocity), phi = atan2(U_P,
// U_T) by fast_atan2's polynomial, the section from PackedSectionTables (the rotor's tables
// on one grid), Prandtl's factor from PrandtlTipLoss's nodes, the element's lift and drag
// resolved on the blade, summed per blade. What differs from the scalar loop is rounding: fused multiply-adds,
// the sums' order, the packed tables' interpolation (tests/unit/blade_row_test.cpp states the
// bound). On one machine the result is bit for bit the same from run to run: no threads, a
// fixed order.

#include <cstdint>
#include <vector>

#include "sim_core/aero/packed_section_tables.h"

namespace evtol {

inline constexpr int kBladeRowLanes = 4;
// Blades per call at most (a rotor with more calls again).
inline constexpr int kBladeRowMaxBlades = 8;

// Four lanes of one value, one aligned register's load.
struct alignas(32) BladeRowLanes {
  double v[kBladeRowLanes];
};

// Four elements' constants, one block per four lanes, so that one pointer walks the row. The
// row is padded with zero elements (no chord, no width: they carry nothing) to a multiple of
// kBladeRowLanes.
struct alignas(32) BladeRowBlock {
  double r_m[kBladeRowLanes], chord_m[kBladeRowLanes], dr_m[kBladeRowLanes], pitch_rad[kBladeRowLanes];
  double tip_exponent[kBladeRowLanes];  // b (1 - r/R) / (2 r/R)
  double annulus_area[kBladeRowLanes];  // a_j = 2 x_j dx_j
  double lane_real[kBladeRowLanes];     // 1 for an element, 0 for padding
  std::int64_t table_node[kBladeRowLanes];  // first node of the element's packed table
};

struct BladeRowElements {
  int padded = 0;  // the rotor's elements per blade rounded up to a multiple of kBladeRowLanes
  std::vector<BladeRowBlock> blocks;  // padded / kBladeRowLanes
};

struct BladeRowInput {
  int blades = 0;  // in this call, 1 .. kBladeRowMaxBlades
  // Per blade: U_T, U_P = x0 + r x1 before the extras.
  double ut0[kBladeRowMaxBlades] = {}, ut1[kBladeRowMaxBlades] = {}, up0[kBladeRowMaxBlades] = {},
         up1[kBladeRowMaxBlades] = {};
  // Per element (padded entries zero), or null: the annulus's inflow above the mean and its
  // swirl ((lambda_j - l0) Omega R, sigma_j Omega R), the same for every blade.
  const double* up_extra = nullptr;
  const double* ut_extra = nullptr;
  // Per blade and element (blade k's from k * padded, padded entries zero), or null: the
  // external velocity's components along e_t and z_hub.
  const double* ext_t = nullptr;
  const double* ext_z = nullptr;
  double collective_rad = 0.0;
  double inv_speed_of_sound = 0.0;
  double rho_over_mu = 0.0;
  double half_rho = 0.0;
  double inv_blades = 0.0;
  bool prandtl = true;  // Prandtl's tip loss, else F = 1
};

// Per element (padded length), summed over the blades, or null when the inflow is not
// annular: thrust and torque added, the tip factor (1 where the element sees no air).
struct AnnulusRow {
  double* thrust = nullptr;
  double* torque = nullptr;
  double* tip = nullptr;
};

// Each blade's sums: tangential and normal force (along e_t and z_hub), their moments r F,
// the section moments q c^2 dr cm, and the F-weighted area sum F a_j / b.
struct BladeRowSums {
  double ft = 0.0, fn = 0.0, rft = 0.0, rfn = 0.0, m = 0.0, area = 0.0;
};

// The packed grid's Mach and Reynolds levels as the row compares and interpolates them: per
// level the key compared (M, Re), the variable interpolated (M, Re^-1/2) and 1 / (its next
// level's minus its own; 0 at the last), each four times over (one aligned load for all
// lanes). Built once with the rotor, not at each call; any number of levels.
struct BladeRowLevels {
  int count = 0;
  std::vector<BladeRowLanes> key, x, inv;
};
struct BladeRowGrid {
  BladeRowLevels mach, reynolds;
};
BladeRowGrid blade_row_grid(const PackedSectionTables& tables);

// Whether this CPU runs blade_row_avx2 (AVX2 and FMA; asked once).
bool blade_row_avx2_supported() noexcept;

// Requires blade_row_avx2_supported(). out: one per blade of the call.
void blade_row_avx2(const BladeRowElements& el, const PackedSectionTables& tables, const BladeRowGrid& grid,
                    const BladeRowInput& in, const AnnulusRow& ann, BladeRowSums* out) noexcept;

}  // namespace evtol
