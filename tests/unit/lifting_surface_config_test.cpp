#include "sim_core/config/lifting_surface_config.h"

#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "support/config_error.h"

#include "sim_core/math/units.h"

namespace evtol {
namespace {

const std::filesystem::path kWings = std::filesystem::path(EVTOL_SOURCE_DIR) / "config/wings";

std::string wing_variant(const std::string& from, const std::string& to) {
  std::ifstream in(kWings / "paper_wing_vtail.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  // The copy lives in /tmp: point it at the shipped airfoils.
  const std::string dir_key = "airfoil_dir: ../airfoils";
  for (auto p = text.find(dir_key); p != std::string::npos; p = text.find(dir_key)) {
    text.replace(p, dir_key.size(), "airfoil_dir: " + (kWings.parent_path() / "airfoils").string());
  }
  const auto path = std::filesystem::temp_directory_path() /
                    (std::string("evtol_wing_") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

TEST(LiftingSurfaceConfig, PaperSurfacesMatchTables3And4) {
  const auto s = load_lifting_surfaces_file((kWings / "paper_wing_vtail.yaml").string());
  ASSERT_EQ(s.size(), 2u);
  const VortexLattice vl(s);
  EXPECT_EQ(vl.panel_count(), 2 * (2 * 20 * 2));  // 20 x 2 per side, two surfaces
  EXPECT_EQ(vl.control_count(), 4);
  // Table 3: span 8 m, root chord 1.36 m, taper 0.57 -> S = b c_r (1 + taper) / 2 = 8.54 m^2.
  EXPECT_NEAR(vl.reference_area_m2(0), 8.0 * 1.36 * 1.57 / 2.0, 1e-9);
  // Table 4: mean chord 0.9 m.
  EXPECT_NEAR(s[1].root_chord_m * (1.0 + s[1].taper) / 2.0, 0.9, 2e-3);
  EXPECT_NEAR(s[1].dihedral_rad, deg_to_rad(38.0), 1e-12);
}

TEST(LiftingSurfaceConfig, ErrorsNameFileKeyAndExpectation) {
  std::string path = wing_variant("taper: 0.57", "taper: -0.57");
  EXPECT_NE(test::config_error_of([&] { load_lifting_surfaces_file(path); }).find(path + ": surfaces[0].taper: must be > 0, got -0.57"),
            std::string::npos);
  path = wing_variant("span_fraction: [0.6, 0.9], chord_fraction: 0.3, side: left",
                      "span_fraction: [0.9, 0.6], chord_fraction: 0.3, side: left");
  EXPECT_NE(test::config_error_of([&] { load_lifting_surfaces_file(path); }).find("surfaces[0].controls[1].span_fraction: expected [from, to]"),
            std::string::npos);
  path = wing_variant("chord_fraction: 0.3, side: left}", "chord_fraction: 0.25, side: left}");
  EXPECT_NE(test::config_error_of([&] { load_lifting_surfaces_file(path); }).find("share one chord fraction"), std::string::npos);
  path = wing_variant("dihedral_deg: 38.0", "dihedral_deg: 38.0\n    dihedral: 5");
  EXPECT_NE(test::config_error_of([&] { load_lifting_surfaces_file(path); }).find("surfaces[1].dihedral: unknown key"), std::string::npos);
}

TEST(LiftingSurfaceConfig, AnAircraftRefusesAWingFileWithPropellers) {
  // config/wings/prowim.yaml lists the PROWIM wind-tunnel propellers.
  const std::string path = (kWings / "prowim.yaml").string();
  EXPECT_NE(test::config_error_of([&] { load_lifting_surfaces_file(path); }).find("propellers: a wing file's propellers"),
            std::string::npos);
  EXPECT_EQ(load_lifting_surfaces_file(path, true).size(), 1u);
}

}  // namespace
}  // namespace evtol
