#pragma once
// One blade of a rigid hub, all its elements at once: the vectorised form of the loop in
// Rotor::rigid_blade_loads (rotor.cpp, the reference and the fallback), four elements per
// AVX2 instruction (blade_row_avx2.cpp, compiled for AVX2 and FMA and used only where the
// CPU has them).
//
// The same physics, term for term (rotor.h): along the blade U_T = ut0 + r ut1, U_P = up0 +
// r up1 (plus the annulus's inflow and swirl and the external velocity), phi = atan2(U_P,
// U_T) by fast_atan2's polynomial, the section from PackedSectionTables (the rotor's tables
// on one grid), Prandtl's factor from PrandtlTipLoss's nodes, the element's lift and drag
// resolved on the blade. What differs from the scalar loop is rounding: fused multiply-adds,
// the sums' order, the packed tables' interpolation (tests/unit/blade_row_test.cpp states the
// bound). On one machine the result is bit for bit the same from run to run: no threads, a
// fixed order.

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "sim_core/aero/packed_section_tables.h"

namespace evtol {

// The elements' constants as arrays, padded with zero elements (no chord, no width: they
// carry nothing) to a multiple of kBladeRowLanes, 32-byte aligned.
inline constexpr int kBladeRowLanes = 4;
// Mach and Reynolds levels of the packed grid at most (a rotor with more runs the scalar
// loop).
inline constexpr int kBladeRowMaxLevels = 32;

template <class T>
class AlignedBuffer {
 public:
  AlignedBuffer() = default;
  AlignedBuffer(const AlignedBuffer& o) { *this = o; }
  // A moved vector keeps its heap block, so the aligned pointer stays valid.
  AlignedBuffer(AlignedBuffer&& o) noexcept
      : storage_(std::move(o.storage_)), data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  AlignedBuffer& operator=(AlignedBuffer&& o) noexcept {
    storage_ = std::move(o.storage_);
    data_ = std::exchange(o.data_, nullptr);
    size_ = std::exchange(o.size_, 0);
    return *this;
  }
  AlignedBuffer& operator=(const AlignedBuffer& o) {
    if (this != &o) {
      resize(o.size_);
      std::copy(o.data_, o.data_ + o.size_, data_);
    }
    return *this;
  }
  // n zero values.
  void resize(int n) {
    size_ = n;
    storage_.assign(static_cast<std::size_t>(n) + 32 / sizeof(T), T{});
    const auto a = reinterpret_cast<std::uintptr_t>(storage_.data());
    data_ = reinterpret_cast<T*>((a + 31) & ~std::uintptr_t{31});
  }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](int i) { return data_[i]; }

 private:
  std::vector<T> storage_;
  T* data_ = nullptr;
  int size_ = 0;
};

struct BladeRowElements {
  int count = 0;   // the rotor's elements per blade
  int padded = 0;  // count rounded up to a multiple of kBladeRowLanes
  AlignedBuffer<double> r_m, chord_m, dr_m, pitch_rad;
  AlignedBuffer<double> tip_exponent;  // b (1 - r/R) / (2 r/R)
  AlignedBuffer<double> annulus_area;  // a_j = 2 x_j dx_j
  AlignedBuffer<double> lane_real;     // 1 for an element, 0 for padding
  AlignedBuffer<std::int64_t> table_node;  // first node of the element's packed table
};

struct BladeRowInput {
  double ut0 = 0.0, ut1 = 0.0, up0 = 0.0, up1 = 0.0;  // U_T, U_P = x0 + r x1 before the extras
  // Per element (padded entries zero), or null: the annulus's inflow above the mean and its
  // swirl ((lambda_j - l0) Omega R, sigma_j Omega R), and the external velocity's
  // components along e_t and z_hub.
  const double* up_extra = nullptr;
  const double* ut_extra = nullptr;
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

// The blade's sums: tangential and normal force (along e_t and z_hub), their moments r F,
// the section moments q c^2 dr cm, and the F-weighted area sum F a_j / b.
struct BladeRowSums {
  double ft = 0.0, fn = 0.0, rft = 0.0, rfn = 0.0, m = 0.0, area = 0.0;
};

// Whether this CPU runs blade_row_avx2 (AVX2 and FMA; asked once).
bool blade_row_avx2_supported() noexcept;

// Requires blade_row_avx2_supported().
void blade_row_avx2(const BladeRowElements& el, const PackedSectionTables& tables, const BladeRowInput& in,
                    const AnnulusRow& ann, BladeRowSums& out) noexcept;

}  // namespace evtol
