#include "sim_core/aero/airfoil_table.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/config/airfoil_loader.h"
#include "common/config_node.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

PolarData thin_polar(double mach, double slope, double reynolds = 1e6, double cd0 = 0.008) {
  PolarData p;
  p.mach = mach;
  p.reynolds = reynolds;
  for (int i = -12; i <= 14; ++i) {
    const double a = deg_to_rad(i);
    p.alpha_rad.push_back(a);
    p.cl.push_back(slope * a);
    p.cd.push_back(cd0 + 0.5 * a * a);
    p.cm.push_back(-0.01);
  }
  return p;
}

TEST(AirfoilTable, ReproducesDataInsideItsRange) {
  const AirfoilTable t("thin", {thin_polar(0.0, 6.0)}, {10.0});
  for (int i = -12; i <= 14; ++i) {
    const SectionCoefficients c = t.lookup(deg_to_rad(i), 0.0);
    EXPECT_NEAR(c.cl, 6.0 * deg_to_rad(i), 1e-9) << i;
    EXPECT_NEAR(c.cm, -0.01, 1e-12);
  }
}

TEST(AirfoilTable, ViternaAtNinetyDegreesIsAFlatPlate) {
  // Viterna-Corrigan: CL(90) = 0, CD(90) = CDmax = 1.11 + 0.018 AR.
  const AirfoilTable t("thin", {thin_polar(0.0, 6.0)}, {10.0});
  const SectionCoefficients c90 = t.lookup(deg_to_rad(90.0), 0.0);
  EXPECT_NEAR(c90.cl, 0.0, 1e-9);
  EXPECT_NEAR(c90.cd, 1.11 + 0.018 * 10.0, 1e-9);
  const SectionCoefficients cm90 = t.lookup(deg_to_rad(-90.0), 0.0);
  EXPECT_NEAR(cm90.cl, 0.0, 1e-9);
  EXPECT_NEAR(cm90.cd, 1.29, 1e-9);
}

TEST(AirfoilTable, FullCircleIsContinuousPeriodicAndFinite) {
  const AirfoilTable t("thin", {thin_polar(0.0, 6.0)}, {10.0});
  SectionCoefficients prev = t.lookup(-kPi, 0.0);
  double max_jump_cl = 0.0, max_jump_cd = 0.0;
  for (int i = 1; i <= 3600; ++i) {
    const double a = -kPi + i * (2.0 * kPi / 3600.0);
    const SectionCoefficients c = t.lookup(a, 0.0);
    ASSERT_TRUE(std::isfinite(c.cl) && std::isfinite(c.cd) && std::isfinite(c.cm)) << a;
    ASSERT_GT(c.cd, 0.0) << a;
    max_jump_cl = std::max(max_jump_cl, std::abs(c.cl - prev.cl));
    max_jump_cd = std::max(max_jump_cd, std::abs(c.cd - prev.cd));
    prev = c;
  }
  // 0.1 deg steps: the steepest slope is the attached lift curve, 6/rad * 0.00175 rad.
  EXPECT_LT(max_jump_cl, 0.02);
  EXPECT_LT(max_jump_cd, 0.02);
  const SectionCoefficients a = t.lookup(deg_to_rad(30.0), 0.0);
  const SectionCoefficients b = t.lookup(deg_to_rad(30.0 + 720.0), 0.0);
  EXPECT_DOUBLE_EQ(a.cl, b.cl);
  // Reversed flow at 180 deg: no lift.
  EXPECT_NEAR(t.lookup(kPi, 0.0).cl, 0.0, 1e-9);
}

TEST(AirfoilTable, AnglesOutsideTheCircleWrapAsStdRemainderDoes) {
  // The lookup's one-turn shortcut against the library's remainder, bit for bit: angles
  // through +-5 turns, the boundaries +-pi and +-3 pi and their neighbours.
  const AirfoilTable t("thin", {thin_polar(0.0, 6.0)}, {10.0});
  std::vector<double> angles;
  for (int i = -20000; i <= 20000; ++i) angles.push_back(i * (5.0 * kPi / 20000.0) + 1e-7 * i);
  for (double edge : {kPi, -kPi, 3.0 * kPi, -3.0 * kPi}) {
    angles.push_back(edge);
    angles.push_back(std::nextafter(edge, 0.0));
    angles.push_back(std::nextafter(edge, 10.0 * edge));
  }
  for (double a : angles) {
    double wrapped = std::remainder(a, 2.0 * kPi);
    if (wrapped >= kPi) wrapped -= 2.0 * kPi;
    ASSERT_TRUE(wrapped >= -kPi && wrapped < kPi) << a;
    const SectionCoefficients got = t.lookup(a, 0.0), want = t.lookup(wrapped, 0.0);
    ASSERT_EQ(got.cl, want.cl) << a;
    ASSERT_EQ(got.cd, want.cd) << a;
    ASSERT_EQ(got.cm, want.cm) << a;
  }
}

TEST(AirfoilTable, NonFiniteAlphaGivesAFiniteAnswer) {
  const AirfoilTable t("thin", {thin_polar(0.0, 6.0)}, {10.0});
  EXPECT_TRUE(std::isfinite(t.lookup(std::nan(""), 0.0).cd));  // defined behaviour, no UB
  EXPECT_TRUE(std::isfinite(t.lookup(1e300, 0.0).cl));
}

TEST(AirfoilTable, InterpolatesAndClampsInMach) {
  const AirfoilTable t("m", {thin_polar(0.2, 6.0), thin_polar(0.6, 7.0)}, {10.0});
  const double a = deg_to_rad(4.0);
  EXPECT_NEAR(t.lookup(a, 0.4).cl, 6.5 * a, 1e-9);
  EXPECT_NEAR(t.lookup(a, 0.0).cl, 6.0 * a, 1e-9);
  EXPECT_NEAR(t.lookup(a, 0.9).cl, 7.0 * a, 1e-9);
}

TEST(AirfoilTable, InterpolatesInReynoldsNumberAsLaminarFrictionDoes) {
  // Two Reynolds numbers, two Machs each: between the Reynolds numbers the coefficients are
  // linear in Re^-1/2, so a drag that scales as Re^-1/2 (Blasius' laminar friction) is
  // exact between the tables; outside them the nearest table holds.
  const double re0 = 2e4, re1 = 8e4;
  auto cd0 = [](double re) { return 1.328 / std::sqrt(re) * 2.0; };  // both faces
  const AirfoilTable t("re", {thin_polar(0.0, 5.0, re0, cd0(re0)), thin_polar(0.3, 5.5, re0, cd0(re0)),
                              thin_polar(0.0, 6.0, re1, cd0(re1)), thin_polar(0.3, 6.5, re1, cd0(re1))},
                       {10.0});
  ASSERT_EQ(t.reynolds().size(), 2u);
  for (double re : {2e4, 3e4, 4.5e4, 8e4}) EXPECT_NEAR(t.lookup(0.0, 0.0, re).cd, cd0(re), 1e-12) << re;
  EXPECT_NEAR(t.lookup(0.0, 0.0, 1e4).cd, cd0(re0), 1e-12);
  EXPECT_NEAR(t.lookup(0.0, 0.0, 1e6).cd, cd0(re1), 1e-12);
  // Mach and Reynolds together: bilinear in (Mach, Re^-1/2).
  const double a = deg_to_rad(4.0), s = (1.0 / std::sqrt(4e4) - 1.0 / std::sqrt(re0)) /
                                        (1.0 / std::sqrt(re1) - 1.0 / std::sqrt(re0));
  EXPECT_NEAR(t.lookup(a, 0.15, 4e4).cl, (5.25 + s * 1.0) * a, 1e-9);
  // No Reynolds number (or a non-finite one) takes the highest table, never a NaN.
  EXPECT_NEAR(t.lookup(a, 0.0).cl, 6.0 * a, 1e-9);
  EXPECT_NEAR(t.lookup(a, 0.0, std::nan("")).cl, 6.0 * a, 1e-9);
  // Tables that do not form a grid are refused.
  EXPECT_THROW(AirfoilTable("bad", {thin_polar(0.0, 5.0, re0), thin_polar(0.3, 5.5, re0), thin_polar(0.0, 6.0, re1)},
                            {10.0}),
               std::invalid_argument);
}

TEST(AirfoilTable, BlendAcrossReynoldsGridsEqualsTheBlendOfTwoLookups) {
  const AirfoilTable a("a", {thin_polar(0.0, 5.0, 2e4, 0.03), thin_polar(0.0, 6.0, 8e4, 0.015)}, {10.0});
  const AirfoilTable b("b", {thin_polar(0.0, 5.5, 5e4, 0.02), thin_polar(0.0, 6.2, 2e5, 0.01)}, {10.0});
  const AirfoilTable ab = AirfoilTable::blended(a, b, 0.4);
  double worst = 0.0;
  for (double alpha = -0.5; alpha < 0.5; alpha += 0.013) {
    for (double re : {1e4, 2e4, 3.3e4, 5e4, 7e4, 8e4, 1.2e5, 2e5, 5e5}) {
      const SectionCoefficients ca = a.lookup(alpha, 0.0, re), cb = b.lookup(alpha, 0.0, re);
      const SectionCoefficients c = ab.lookup(alpha, 0.0, re);
      worst = std::max({worst, std::abs(c.cl - (ca.cl + 0.4 * (cb.cl - ca.cl))),
                        std::abs(c.cd - (ca.cd + 0.4 * (cb.cd - ca.cd)))});
    }
  }
  EXPECT_LT(worst, 1e-13);
}

class AirfoilFile : public ::testing::Test {
 protected:
  std::string write(const std::string& stem, const std::string& text) {
    // One directory per test: ctest runs tests as parallel processes.
    const auto dir = std::filesystem::temp_directory_path() /
                     (std::string("evtol_airfoil_") +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    const auto path = dir / (stem + ".yaml");
    std::ofstream(path) << text;
    return path.string();
  }
  static std::string error_of(const std::string& path) {
    try {
      load_airfoil(path);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  }
};

constexpr const char* kGood = R"(name: good
description: test
source: synthetic
generator: by hand
post_stall: {model: viterna, aspect_ratio: 10}
tables:
  - mach: 0.0
    reynolds: 1.0e6
    columns: [alpha_deg, cl, cd, cm]
    data:
      - [-5, -0.5, 0.01, 0.0]
      - [0, 0.0, 0.008, 0.0]
      - [5, 0.5, 0.01, 0.0]
)";

TEST_F(AirfoilFile, LoadsAValidFile) {
  const auto t = load_airfoil(write("good", kGood));
  EXPECT_NEAR(t->lookup(deg_to_rad(2.5), 0.0).cl, 0.25, 1e-9);
}

TEST_F(AirfoilFile, BadRowsNameTheRow) {
  std::string bad = kGood;
  bad.replace(bad.find("[5, 0.5"), 7, "[-6, 0.5");
  const std::string path = write("good", bad);
  EXPECT_EQ(error_of(path), path + ": tables[0].data[2]: alpha_deg must be strictly increasing (line 13)");
}

TEST_F(AirfoilFile, TablesThatDoNotFormAReynoldsGridNameTheTable) {
  // A second Reynolds number at the same Mach: a grid. Out of order, or at another Mach: not.
  std::string two = std::string(kGood) + R"(  - mach: 0.0
    reynolds: 2.0e6
    columns: [alpha_deg, cl, cd, cm]
    data:
      - [-5, -0.5, 0.01, 0.0]
      - [5, 0.5, 0.01, 0.0]
)";
  const std::string path = write("good", two);
  EXPECT_NO_THROW(load_airfoil(path));
  std::string unsorted = two;
  unsorted.replace(unsorted.find("reynolds: 2.0e6"), 15, "reynolds: 5.0e5");
  EXPECT_NE(error_of(write("good", unsorted)).find("tables[1].reynolds: tables must be sorted by increasing reynolds"),
            std::string::npos)
      << error_of(write("good", unsorted));
  std::string off_grid = two;
  off_grid.replace(off_grid.rfind("mach: 0.0"), 9, "mach: 0.3");
  EXPECT_NE(error_of(write("good", off_grid)).find("tables[1]: the tables must form a grid"), std::string::npos)
      << error_of(write("good", off_grid));
}

TEST_F(AirfoilFile, NameMustMatchFileAndUnknownKeysFail) {
  EXPECT_NE(error_of(write("other", kGood)).find("name: must equal the file name 'other'"),
            std::string::npos);
  std::string extra = std::string(kGood) + "colour: red\n";
  EXPECT_NE(error_of(write("good", extra)).find("colour: unknown key"), std::string::npos);
}

TEST(ShippedAirfoils, AllLoadAndCoverTheAttachedRange) {
  const std::filesystem::path dir = std::filesystem::path(EVTOL_SOURCE_DIR) / "config/airfoils";
  int count = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    if (f.path().extension() != ".yaml") continue;
    SCOPED_TRACE(f.path().string());
    const auto t = load_airfoil(f.path().string());
    // Every shipped section has an attached-flow lift slope within 30 % of thin-airfoil
    // theory's 2 pi /rad (thickness raises it, viscosity lowers it; XFOIL's low-Re
    // laminar-bubble sections reach about 1.3 x 2 pi).
    const double slope = (t->lookup(deg_to_rad(3.0), 0.0).cl - t->lookup(deg_to_rad(-1.0), 0.0).cl) /
                         deg_to_rad(4.0);
    EXPECT_GT(slope, 0.7 * 2.0 * kPi);
    EXPECT_LT(slope, 1.3 * 2.0 * kPi);
    ++count;
  }
  EXPECT_GE(count, 7);
}

TEST(AirfoilTable, BlendedTableEqualsTheBlendOfTwoLookups) {
  // The paper rotor's blade blends v43030 (Mach 0.2, 0.4) into vr7 (0.2, 0.4, 0.6):
  // the precomputed blend on the union Mach grid must give the blend of the two
  // lookups everywhere, inside, between and beyond both Mach grids, stalled or not.
  const std::string dir = std::string(EVTOL_SOURCE_DIR) + "/config/airfoils/";
  const auto a = load_airfoil(dir + "v43030.yaml"), b = load_airfoil(dir + "vr7.yaml");
  ASSERT_NE(a->machs(), b->machs());
  for (double t : {0.0, 0.3, 0.8}) {
    const AirfoilTable ab = AirfoilTable::blended(*a, *b, t);
    double worst = 0.0;
    for (double alpha = -3.3; alpha < 3.3; alpha += 0.00731) {
      for (double mach : {0.0, 0.2, 0.31, 0.4, 0.47, 0.6, 0.9}) {
        const SectionCoefficients ca = a->lookup(alpha, mach), cb = b->lookup(alpha, mach);
        const SectionCoefficients c = ab.lookup(alpha, mach);
        worst = std::max({worst, std::abs(c.cl - (ca.cl + t * (cb.cl - ca.cl))),
                          std::abs(c.cd - (ca.cd + t * (cb.cd - ca.cd))),
                          std::abs(c.cm - (ca.cm + t * (cb.cm - ca.cm)))});
      }
    }
    EXPECT_LT(worst, 1e-13) << "t " << t;
  }
}

}  // namespace
}  // namespace evtol
