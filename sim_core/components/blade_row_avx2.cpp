// The blade row in AVX2 (blade_row.h): four elements per instruction. The functions below
// the target pragma are compiled for AVX2 and FMA, the rest of the build for the baseline
// x86-64 (a file-wide -mavx2 would also compile the inline library functions it
// instantiates for AVX2, and the linker may keep those copies for every caller). Rotor
// calls it only where blade_row_avx2_supported() says the CPU has both (never off x86-64).

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <cstdint>
#include <type_traits>

#include "sim_core/aero/airfoil_table.h"
#include "sim_core/aero/prandtl_tip_loss.h"
#include "sim_core/components/blade_row.h"
#include "sim_core/math/cpu_features.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

BladeRowLevels row_levels(const std::vector<double>& keys, const std::vector<double>& xs,
                          const std::vector<double>& invs) {
  BladeRowLevels lv;
  lv.count = static_cast<int>(xs.size());
  for (int l = 0; l < lv.count; ++l) {
    const auto u = static_cast<std::size_t>(l);
    const double inv = l + 1 < lv.count ? invs[u] : 0.0;
    lv.key.push_back({{keys[u], keys[u], keys[u], keys[u]}});
    lv.x.push_back({{xs[u], xs[u], xs[u], xs[u]}});
    lv.inv.push_back({{inv, inv, inv, inv}});
  }
  return lv;
}

}  // namespace

BladeRowGrid blade_row_grid(const PackedSectionTables& tables) {
  return {row_levels(tables.machs(), tables.machs(), tables.inv_dmach()),
          row_levels(tables.reynolds(), tables.inv_sqrt_re(), tables.inv_ds())};
}

#if !defined(__x86_64__)
bool blade_row_avx2_supported() noexcept { return false; }
void blade_row_avx2(const BladeRowElements&, const PackedSectionTables&, const BladeRowGrid&, const BladeRowInput&,
                    const AnnulusRow&, BladeRowSums*) noexcept {}
#else

bool blade_row_avx2_supported() noexcept { return cpu_has_avx2_fma(); }

#pragma GCC push_options
#pragma GCC target("avx2,fma")

namespace {

using V = __m256d;

inline V splat(double x) { return _mm256_set1_pd(x); }
inline V abs_v(V x) { return _mm256_andnot_pd(splat(-0.0), x); }
inline V lerp(V a, V b, V t) { return _mm256_fmadd_pd(t, _mm256_sub_pd(b, a), a); }

// fast_atan2 (math/fast_atan2.h) on four lanes: the same octant reduction and polynomial.
// Lanes with x = y = 0 are the caller's to mask (they give 0 here, not a NaN).
inline V atan2_v(V y, V x) {
  const V ax = abs_v(x), ay = abs_v(y);
  const V hi = _mm256_max_pd(ax, ay), lo = _mm256_min_pd(ax, ay);
  // t = lo / hi, and past tan(pi/8) (t - 1) / (t + 1) = (lo - hi) / (lo + hi): one division.
  const V big = _mm256_cmp_pd(lo, _mm256_mul_pd(splat(0.41421356237309503), hi), _CMP_GT_OQ);
  V t = _mm256_div_pd(_mm256_blendv_pd(lo, _mm256_sub_pd(lo, hi), big),
                      _mm256_max_pd(_mm256_blendv_pd(hi, _mm256_add_pd(lo, hi), big), splat(1e-300)));
  const V offset = _mm256_and_pd(big, splat(0.25 * kPi));
  const V s = _mm256_mul_pd(t, t);
  V p = splat(0.030925078901926705);
  p = _mm256_fmadd_pd(p, s, splat(-0.05893047491000251));
  p = _mm256_fmadd_pd(p, s, splat(0.0756905451287215));
  p = _mm256_fmadd_pd(p, s, splat(-0.0907920312745745));
  p = _mm256_fmadd_pd(p, s, splat(0.11110454013260344));
  p = _mm256_fmadd_pd(p, s, splat(-0.14285693672363728));
  p = _mm256_fmadd_pd(p, s, splat(0.1999999968271267));
  p = _mm256_fmadd_pd(p, s, splat(-0.333333333315701));
  p = _mm256_fmadd_pd(p, s, splat(0.99999999999999));
  V r = _mm256_fmadd_pd(t, p, offset);
  r = _mm256_blendv_pd(r, _mm256_sub_pd(splat(0.5 * kPi), r), _mm256_cmp_pd(ay, ax, _CMP_GT_OQ));
  r = _mm256_blendv_pd(r, _mm256_sub_pd(splat(kPi), r), _mm256_cmp_pd(x, _mm256_setzero_pd(), _CMP_LT_OQ));
  return _mm256_or_pd(r, _mm256_and_pd(y, splat(-0.0)));  // the sign of y
}

// Interval index and weight of x on increasing levels (AirfoilTable's clamped linear
// interpolation): index counts the inner levels below x, weight = (x - x_index) inv_index
// held to [0, 1]. `key` is what is compared with the levels, `x` what is interpolated (Re
// against Re^-1/2).
struct Interval {
  V index, weight;
};
inline Interval interval_of(const BladeRowLevels& lv, V key_v, V x_v) {
  if (lv.count == 1) return {_mm256_setzero_pd(), _mm256_setzero_pd()};
  const BladeRowLanes* const key = lv.key.data();
  const BladeRowLanes* const x = lv.x.data();
  const BladeRowLanes* const inv = lv.inv.data();
  V index = _mm256_setzero_pd(), base = _mm256_load_pd(x[0].v), scale = _mm256_load_pd(inv[0].v);
  for (int l = 1; l < lv.count - 1; ++l) {
    const V above = _mm256_cmp_pd(key_v, _mm256_load_pd(key[l].v), _CMP_GT_OQ);
    index = _mm256_add_pd(index, _mm256_and_pd(above, splat(1.0)));
    base = _mm256_blendv_pd(base, _mm256_load_pd(x[l].v), above);
    scale = _mm256_blendv_pd(scale, _mm256_load_pd(inv[l].v), above);
  }
  const V w = _mm256_mul_pd(_mm256_sub_pd(x_v, base), scale);
  // max/min return their second operand when one is NaN: this order keeps a NaN weight
  // (a NaN speed of sound), so that the loads come out NaN as in the scalar loop; the
  // index, from comparisons, stays a valid one.
  return {index, _mm256_min_pd(splat(1.0), _mm256_max_pd(_mm256_setzero_pd(), w))};
}

// Four lanes' (a, b, c, d) rows to columns: returns the first three columns.
inline void transpose3(V r0, V r1, V r2, V r3, V& c0, V& c1, V& c2) {
  const V t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const V t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
}
inline void transpose4(V r0, V r1, V r2, V r3, V& c0, V& c1, V& c2, V& c3) {
  const V t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const V t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

inline double hsum(V v) {
  const __m128d lo = _mm256_castpd256_pd128(v), hi = _mm256_extractf128_pd(v, 1);
  const __m128d s = _mm_add_pd(lo, hi);
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

}  // namespace

void blade_row_avx2(const BladeRowElements& el, const PackedSectionTables& tables, const BladeRowGrid& grid,
                    const BladeRowInput& in, const AnnulusRow& ann, BladeRowSums* out) noexcept {
  const int na = tables.alpha_count();
  const std::int64_t mach_stride = tables.machs().size() > 1 ? na : 0;
  const std::int64_t re_stride = tables.reynolds().size() > 1 ? static_cast<std::int64_t>(tables.machs().size()) * na : 0;
  const V zero = _mm256_setzero_pd(), one = splat(1.0);
  const double* nodes = PrandtlTipLoss::node_data();
  const V re_highest = splat(tables.reynolds().back());
  // Hoisted: the stores into the annulus sums might otherwise alias them.
  const BladeRowBlock* const blocks = el.blocks.data();
  const double* const up_extra = in.up_extra;
  const double* const ut_extra = in.ut_extra;
  const V collective = splat(in.collective_rad), inv_a = splat(in.inv_speed_of_sound);
  const V rho_over_mu = splat(in.rho_over_mu), half_rho = splat(in.half_rho);
  const bool prandtl = in.prandtl, annular = ann.thrust != nullptr;
  double* const ann_thrust = ann.thrust;
  double* const ann_torque = ann.torque;
  double* const ann_tip = ann.tip;
  const int padded = el.padded;
  alignas(32) std::int64_t node[4], tip_i[4];

  for (int k_blade = 0; k_blade < in.blades; ++k_blade) {
    const V ut0 = splat(in.ut0[k_blade]), ut1 = splat(in.ut1[k_blade]);
    const V up0 = splat(in.up0[k_blade]), up1 = splat(in.up1[k_blade]);
    const std::ptrdiff_t blade_start = static_cast<std::ptrdiff_t>(k_blade) * padded;
    const double* const ext_t = in.ext_t != nullptr ? in.ext_t + blade_start : nullptr;
    const double* const ext_z = in.ext_z != nullptr ? in.ext_z + blade_start : nullptr;
    V s_ft = zero, s_fn = zero, s_rft = zero, s_rfn = zero, s_m = zero, s_area = zero;
    for (int j = 0; j < padded; j += kBladeRowLanes) {
      const BladeRowBlock& blk = blocks[j / kBladeRowLanes];
      const V r = _mm256_load_pd(blk.r_m);
      V ut = _mm256_fmadd_pd(r, ut1, ut0), up = _mm256_fmadd_pd(r, up1, up0);
      if (up_extra != nullptr) {
        up = _mm256_add_pd(up, _mm256_loadu_pd(up_extra + j));
        ut = _mm256_sub_pd(ut, _mm256_loadu_pd(ut_extra + j));
      }
      if (ext_t != nullptr) {
        ut = _mm256_sub_pd(ut, _mm256_loadu_pd(ext_t + j));
        up = _mm256_add_pd(up, _mm256_loadu_pd(ext_z + j));
      }
      const V real = _mm256_cmp_pd(_mm256_load_pd(blk.lane_real), zero, _CMP_GT_OQ);
      const V w2 = _mm256_fmadd_pd(ut, ut, _mm256_mul_pd(up, up));
      // Elements that see air; the others carry nothing (and count F = 1 in their annulus). A
      // NaN stays live, as in the scalar loop, so that it reaches the state and its guard.
      const V live = _mm256_and_pd(real, _mm256_cmp_pd(w2, zero, _CMP_NLE_UQ));
      const V w = _mm256_sqrt_pd(w2);
      const V inv_w = _mm256_and_pd(live, _mm256_div_pd(one, _mm256_max_pd(w, splat(1e-300))));
      const V chord = _mm256_load_pd(blk.chord_m);

      // The section table: alpha wrapped to [-pi, pi) and its grid index (AirfoilTable::lookup).
      V alpha = _mm256_sub_pd(_mm256_add_pd(collective, _mm256_load_pd(blk.pitch_rad)),
                              atan2_v(up, ut));
      // (Exact for any angle a flight meets; beyond about 1e15 rad the product is inexact,
      // where std::remainder is not: no physical state.)
      const V turns = _mm256_floor_pd(_mm256_mul_pd(_mm256_add_pd(alpha, splat(kPi)), splat(0.5 / kPi)));
      alpha = _mm256_fnmadd_pd(turns, splat(2.0 * kPi), alpha);
      V u = _mm256_mul_pd(_mm256_add_pd(alpha, splat(kPi)), splat(1.0 / AirfoilTable::kGridStep_rad));
      u = _mm256_min_pd(_mm256_max_pd(u, zero), splat(static_cast<double>(na - 1)));  // NaN -> 0
      const V ui = _mm256_min_pd(_mm256_floor_pd(u), splat(static_cast<double>(na - 2)));
      const V ta = _mm256_sub_pd(u, ui);
      const V mach = _mm256_mul_pd(w, inv_a);
      const Interval im = interval_of(grid.mach, mach, mach);
      // Reynolds: a lane with none (padding, no air) reads the highest level, as lookup() does.
      V re = _mm256_mul_pd(_mm256_mul_pd(w, chord), rho_over_mu);
      re = _mm256_blendv_pd(re_highest, re, _mm256_cmp_pd(re, zero, _CMP_GT_OQ));
      const V s_re = _mm256_div_pd(one, _mm256_sqrt_pd(re));
      const Interval ir = interval_of(grid.reynolds, re, s_re);
      const __m256i n_lane = _mm256_add_epi64(
          _mm256_load_si256(reinterpret_cast<const __m256i*>(blk.table_node)),
          _mm256_cvtepi32_epi64(_mm256_cvttpd_epi32(_mm256_fmadd_pd(
              ir.index, splat(static_cast<double>(re_stride)),
              _mm256_fmadd_pd(im.index, splat(static_cast<double>(mach_stride)), ui)))));
      _mm256_store_si256(reinterpret_cast<__m256i*>(node), n_lane);
      V row[4];
      // Lane k's section: its weights broadcast from the lane (in registers), its eight corners.
      const auto section = [&](auto lane) {
        constexpr int k = decltype(lane)::value;
        constexpr int all_k = k * 0x55;  // (k, k, k, k)
        const double* p = tables.node(node[k]);
        const V t_a = _mm256_permute4x64_pd(ta, all_k), t_m = _mm256_permute4x64_pd(im.weight, all_k),
                t_r = _mm256_permute4x64_pd(ir.weight, all_k);
        const double* pm = p + PackedSectionTables::kNodeDoubles * mach_stride;
        const double* pr = p + PackedSectionTables::kNodeDoubles * re_stride;
        const double* prm = pr + PackedSectionTables::kNodeDoubles * mach_stride;
        // Along alpha from a node's values and differences: lanes 0-2 are cl, cd, cm, v + t d,
        // as lerp's a + t (b - a) bit for bit; lane 3 is not read.
        const V a00 = _mm256_fmadd_pd(t_a, _mm256_loadu_pd(p + 3), _mm256_loadu_pd(p));
        const V a01 = _mm256_fmadd_pd(t_a, _mm256_loadu_pd(pm + 3), _mm256_loadu_pd(pm));
        const V a10 = _mm256_fmadd_pd(t_a, _mm256_loadu_pd(pr + 3), _mm256_loadu_pd(pr));
        const V a11 = _mm256_fmadd_pd(t_a, _mm256_loadu_pd(prm + 3), _mm256_loadu_pd(prm));
        row[k] = lerp(lerp(a00, a01, t_m), lerp(a10, a11, t_m), t_r);
      };
      section(std::integral_constant<int, 0>{});
      section(std::integral_constant<int, 1>{});
      section(std::integral_constant<int, 2>{});
      section(std::integral_constant<int, 3>{});
      V cl, cd, cm;
      transpose3(row[0], row[1], row[2], row[3], cl, cd, cm);

      // Prandtl's factor F(f), f = tip_exponent W / max(|U_P|, 1e-3 W) (Rotor::tip_factor).
      V tip = one;
      if (prandtl) {
        const V num = _mm256_mul_pd(_mm256_load_pd(blk.tip_exponent), w);
        const V den = _mm256_max_pd(abs_v(up), _mm256_mul_pd(splat(1e-3), w));
        const V inside =
            _mm256_and_pd(live, _mm256_cmp_pd(num, _mm256_mul_pd(splat(PrandtlTipLoss::kFMax), den), _CMP_LT_OQ));
        const V root_f = _mm256_sqrt_pd(_mm256_div_pd(num, _mm256_max_pd(den, splat(1e-300))));
        const V s = _mm256_and_pd(inside, _mm256_mul_pd(root_f, splat(PrandtlTipLoss::kInvStep)));
        const V si = _mm256_min_pd(_mm256_floor_pd(s), splat(PrandtlTipLoss::kIntervals - 1.0));
        _mm256_store_si256(reinterpret_cast<__m256i*>(tip_i), _mm256_cvtepi32_epi64(_mm256_cvttpd_epi32(si)));
        V g_a, sl_a, g_b, sl_b;
        transpose4(_mm256_loadu_pd(nodes + 2 * tip_i[0]), _mm256_loadu_pd(nodes + 2 * tip_i[1]),
                   _mm256_loadu_pd(nodes + 2 * tip_i[2]), _mm256_loadu_pd(nodes + 2 * tip_i[3]), g_a, sl_a, g_b, sl_b);
        const V t = _mm256_sub_pd(s, si);
        const V t2 = _mm256_mul_pd(t, t), t3 = _mm256_mul_pd(t2, t);
        const V c2 =
            _mm256_sub_pd(_mm256_fmsub_pd(splat(3.0), _mm256_sub_pd(g_b, g_a), _mm256_add_pd(sl_a, sl_a)), sl_b);
        const V c3 = _mm256_add_pd(_mm256_fmadd_pd(splat(2.0), _mm256_sub_pd(g_a, g_b), sl_a), sl_b);
        const V f = _mm256_fmadd_pd(c3, t3, _mm256_fmadd_pd(c2, t2, _mm256_fmadd_pd(sl_a, t, g_a)));
        tip = _mm256_blendv_pd(one, f, inside);
      }

      // Lift normal to the section's relative wind, drag along it (rotor.h); the tip factor
      // acts on the lift only without the annular inflow (whose momentum balance has it).
      const V q_dr = _mm256_and_pd(live, _mm256_mul_pd(_mm256_mul_pd(half_rho, w2),
                                                        _mm256_mul_pd(chord, _mm256_load_pd(blk.dr_m))));
      const V dL = _mm256_mul_pd(q_dr, annular ? cl : _mm256_mul_pd(cl, tip));
      const V dD = _mm256_mul_pd(q_dr, cd);
      const V ft = _mm256_mul_pd(_mm256_fnmsub_pd(dL, up, _mm256_mul_pd(dD, ut)), inv_w);
      const V fn = _mm256_mul_pd(_mm256_fmsub_pd(dD, up, _mm256_mul_pd(dL, ut)), inv_w);
      const V rft = _mm256_mul_pd(r, ft);
      if (annular) {
        _mm256_storeu_pd(ann_thrust + j, _mm256_sub_pd(_mm256_loadu_pd(ann_thrust + j), fn));
        _mm256_storeu_pd(ann_torque + j, _mm256_sub_pd(_mm256_loadu_pd(ann_torque + j), rft));
        const V tip_ann = _mm256_and_pd(real, _mm256_blendv_pd(one, tip, live));
        _mm256_storeu_pd(ann_tip + j, _mm256_add_pd(_mm256_loadu_pd(ann_tip + j), tip_ann));
      }
      s_ft = _mm256_add_pd(s_ft, ft);
      s_fn = _mm256_add_pd(s_fn, fn);
      s_rft = _mm256_add_pd(s_rft, rft);
      s_rfn = _mm256_fmadd_pd(r, fn, s_rfn);
      s_m = _mm256_fmadd_pd(_mm256_mul_pd(q_dr, chord), cm, s_m);
      s_area = _mm256_fmadd_pd(_mm256_and_pd(live, tip), _mm256_load_pd(blk.annulus_area), s_area);
    }
    BladeRowSums& o = out[k_blade];
    o.ft = hsum(s_ft);
    o.fn = hsum(s_fn);
    o.rft = hsum(s_rft);
    o.rfn = hsum(s_rfn);
    o.m = hsum(s_m);
    o.area = hsum(s_area) * in.inv_blades;
  }
}

#pragma GCC pop_options
#endif  // __x86_64__

}  // namespace evtol
