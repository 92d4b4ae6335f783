#pragma once
// What the CPU offers beyond the baseline x86-64 the build targets, asked once at run time,
// for the kernels compiled for AVX2 and FMA in files of their own (blade_row_avx2.cpp,
// lattice_columns_avx2.cpp).

namespace evtol {

inline bool cpu_has_avx2_fma() noexcept {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool ok = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return ok;
#else
  return false;
#endif
}

}  // namespace evtol
