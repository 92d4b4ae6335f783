// The campaign library without flying (campaign/): key paths into YAML documents, the
// distributions and their streams, the campaign file's errors, run ranges, and a run whose
// dispersed value a loader refuses (a failed row, not an exception).

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "campaign/campaign_run.h"
#include "campaign/campaign_spec.h"
#include "campaign/distribution.h"
#include "campaign/key_path.h"
#include "campaign/parallel_runs.h"
#include "campaign/run_setup.h"
#include "support/config_error.h"
#include "support/data_file.h"

namespace evtol::campaign {
namespace {

// A campaign file's text, placed as if it were in config/campaigns/ (its relative paths).
const std::string kLabel = test::source_path("config/campaigns/test.yaml");

std::string campaign(const std::string& extra) {
  return "campaign:\n"
         "  name: t\n"
         "  scenario: ../scenarios/paper_ground.yaml\n"
         "  controller: ../controllers/paper_evtol_stub.yaml\n"
         "  mission: ../missions/hover_hop.yaml\n"
         "  runs: 10\n"
         "  seed: 3\n"
         "  max_s: 60\n" +
         extra;
}

std::string error_of(const std::string& text) {
  return test::config_error_of([&] { parse_campaign(text, kLabel); });
}

TEST(KeyPath, ReadsKeysAndIndicesAndSaysWhatIsMissing) {
  const KeyPath p = KeyPath::parse("scenario.wind.gusts[0].amplitude_ned_mps[2]");
  EXPECT_EQ(p.document(), "scenario");
  ASSERT_EQ(p.steps().size(), 4u);
  EXPECT_EQ(*p.steps()[2].index, 0u);
  EXPECT_EQ(*p.steps()[3].index, 2u);
  YAML::Node doc = YAML::Load("scenario: {wind: {gusts: [{amplitude_ned_mps: [0, 0, -4]}]}, seed: 1}");
  EXPECT_EQ(find(doc, p).as<double>(), -4.0);
  assign(doc, p, std::string("2.5"));
  EXPECT_EQ(find(doc, p).as<double>(), 2.5);
  assign(doc, KeyPath::parse("scenario.temperature_offset_k"), std::string("5"));  // a new key
  EXPECT_EQ(doc["scenario"]["temperature_offset_k"].as<double>(), 5.0);
  remove(doc, KeyPath::parse("scenario.seed"));
  EXPECT_FALSE(doc["scenario"]["seed"]);
  try {
    find(doc, KeyPath::parse("scenario.wind.mean.speed_mps"));
    ADD_FAILURE() << "no error";
  } catch (const KeyPathError& e) {
    EXPECT_STREQ(e.what(), "no key 'mean' under 'scenario.wind' (there: gusts)");
  }
  try {
    find(doc, KeyPath::parse("scenario.wind.gusts[3]"));
    ADD_FAILURE() << "no error";
  } catch (const KeyPathError& e) {
    EXPECT_STREQ(e.what(), "'scenario.wind.gusts' has 1 elements, no [3]");
  }
  for (const char* bad : {"scenario", "scenario..seed", "scenario.seed.", "scenario.a[x]", "scenario.a b", "[0].a"}) {
    EXPECT_THROW(KeyPath::parse(bad), std::invalid_argument) << bad;
  }
}

TEST(Distribution, DrawsStayInsideAndRepeatFromTheirSeed) {
  const CampaignSpec spec = parse_campaign(
      campaign("  dispersions:\n"
               "    - {path: scenario.temperature_offset_k, uniform: {min: -5, max: 5}}\n"
               "    - {path: aircraft.mass_kg, normal: {mean: 2000, sigma: 50, min: 1950, max: 2020}}\n"
               "    - {path: scenario.initial.heading_deg, choice: [0, 90, 180]}\n"
               "    - {path: scenario.seed, seed: {}}\n"),
      kLabel);
  ASSERT_EQ(spec.dispersions.size(), 4u);
  double lowest = 1e9, highest = -1e9;
  for (int i = 0; i < 2000; ++i) {
    const std::vector<Draw> v = draw_values(spec, i);
    EXPECT_GE(v[0].number, -5.0);
    EXPECT_LE(v[0].number, 5.0);
    EXPECT_GE(v[1].number, 1950.0);
    EXPECT_LE(v[1].number, 2020.0);
    lowest = std::min(lowest, v[1].number);
    highest = std::max(highest, v[1].number);
    EXPECT_TRUE(v[2].text == "0" || v[2].text == "90" || v[2].text == "180") << v[2].text;
    EXPECT_GE(v[3].number, 0.0);
    EXPECT_LT(v[3].number, 2147483648.0);
    EXPECT_EQ(v[3].number, std::floor(v[3].number));
  }
  EXPECT_LT(lowest, 1952.0);   // the truncation is reached on both sides
  EXPECT_GT(highest, 2018.0);
  // Run i's values depend on (seed, i) alone: the same twice, another run's differ.
  const auto a = draw_values(spec, 7), b = draw_values(spec, 7), c = draw_values(spec, 8);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].text, b[k].text);
  EXPECT_NE(a[0].text, c[0].text);
  // Adding a dispersion leaves the others' values as they were (a stream each).
  const CampaignSpec more = parse_campaign(
      campaign("  dispersions:\n"
               "    - {path: scenario.temperature_offset_k, uniform: {min: -5, max: 5}}\n"
               "    - {path: scenario.origin.altitude_msl_m, uniform: {min: 0, max: 1000}}\n"),
      kLabel);
  EXPECT_EQ(draw_values(more, 7)[0].text, a[0].text);
}

TEST(Campaign, ASetUpAppliesSetAddAndTheCentreOfGravity) {
  const CampaignSpec spec = parse_campaign(
      campaign("  set:\n"
               "    scenario.wind_ned_mps: null\n"
               "    scenario.wind: {mean: {speed_mps: 3, from_deg: 90, reference_height_m: 10, shear: none}}\n"
               "  dispersions:\n"
               "    - {path: scenario.wind.mean.speed_mps, uniform: {min: 4, max: 6}}\n"
               "    - {path: aircraft.mass_kg, uniform: {min: -10, max: 10}, apply: add}\n"
               "    - {path: sensors.barometer.pressure_bias_pa, uniform: {min: 0, max: 1}, apply: scale}\n"
               "    - {cg_shift_body_m: {x: {uniform: {min: 0.01, max: 0.02}}}}\n"),
      kLabel);
  const RunSetup s = make_run_setup(spec, 3);
  EXPECT_EQ(s.scenario.wind.mean.speed_mps, s.values[0].number);
  EXPECT_GE(s.values[0].number, 4.0);
  EXPECT_LE(s.values[0].number, 6.0);
  EXPECT_EQ(s.scenario.wind.mean.from_deg, 90.0);
  EXPECT_EQ(s.aircraft.body.mass_kg, s.values[1].number);  // the file's 2000 kg plus the draw
  EXPECT_NEAR(s.aircraft.body.mass_kg, 2000.0, 10.0);
  EXPECT_EQ(s.scenario.sensors.barometer.pressure_bias_pa, s.values[2].number);
  EXPECT_LE(s.values[2].number, 50.0);  // the file's 50 Pa times 0..1
  // The rotor hubs moved aft by the CG's forward shift (aircraft/cg_shift.h).
  const RunSetup nominal = make_run_setup(parse_campaign(campaign(""), kLabel), 3);
  EXPECT_NEAR(nominal.aircraft.rotors[0].rotor.hub_pos_body_m.x() - s.aircraft.rotors[0].rotor.hub_pos_body_m.x(),
              s.values[3].number, 1e-15);
  EXPECT_EQ(s.values[3].text.empty(), false);
}

TEST(Campaign, BadFilesNameTheFileTheKeyAndWhatWasExpected) {
  const std::string f = kLabel + ": ";
  EXPECT_EQ(error_of(campaign("  dispersions:\n    - {path: scenario.wind.mean.speed_mps, uniform: {min: 0, max: 8}}\n")),
            f + "campaign.dispersions[0].path: no key 'wind' under 'scenario' (there: name, vehicle_id, aircraft, "
                "sensors, seed, origin, initial, wind_ned_mps, temperature_offset_k, timing, lockstep, no_controller, "
                "status_period_frames) in " + test::source_path("config/scenarios/paper_ground.yaml") + " (line 10)");
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: aircraft.mass_kg, uniform: {min: 5, max: 1}}\n"))
                .find(f + "campaign.dispersions[0].uniform.max: must be >= min (5)"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: aircraft.mass_kg}\n"))
                .find("campaign.dispersions[0]: no distribution: give exactly one of uniform"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: aircraft.mass_kg, uniform: {min: 0, max: 1}, "
                              "normal: {mean: 0, sigma: 1}}\n"))
                .find("more than one distribution"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: 'scenario.a[', uniform: {min: 0, max: 1}}\n"))
                .find("campaign.dispersions[0].path: 'scenario.a[' is not a key path"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: weather.wind, uniform: {min: 0, max: 1}}\n"))
                .find("no document 'weather': a key path starts with scenario, aircraft, sensors or mission"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: scenario.origin, uniform: {min: 0, max: 1}}\n"))
                .find("is a map or list; a dispersion sets one value"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: scenario.name, uniform: {min: 0, max: 1}, apply: add}\n"))
                .find("'scenario.name' is 'paper_ground' in"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: aircraft.mass_kg, normal: {mean: 0, sigma: 1, min: 10}}\n"))
                .find("hold under 0.1 % of normal 0 +- 1"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {path: aircraft.mass_kg, uniform: {min: 0, max: 1}}\n"
                              "    - {path: aircraft.mass_kg, uniform: {min: 0, max: 1}}\n"))
                .find("campaign.dispersions[1].path: 'aircraft.mass_kg' is dispersed twice"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  dispersions:\n    - {cg_shift_body_m: {w: {uniform: {min: 0, max: 1}}}}\n"))
                .find("campaign.dispersions[0].cg_shift_body_m.w: unknown key"),
            std::string::npos)
      << error_of(campaign("  dispersions:\n    - {cg_shift_body_m: {w: {uniform: {min: 0, max: 1}}}}\n"));
  EXPECT_NE(error_of(campaign("  criteria:\n    sink: {max: 1}\n")).find("campaign.criteria.sink: unknown metric 'sink', "
                                                                        "expected one of {flight_time_s, "),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  criteria:\n    touchdown_sink_rate_mps: {}\n"))
                .find("expected a limit: {min: A}, {max: B} or both"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  set:\n    scenario.wind.mean.speed_mps: 3\n"))
                .find("campaign.set.scenario.wind.mean.speed_mps: no key 'wind' under 'scenario'"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("  sed: 3\n")).find("campaign.sed: unknown key"), std::string::npos)
      << error_of(campaign("  sed: 3\n"));
  EXPECT_NE(error_of("campaign:\n  name: t\n  scenario: ../scenarios/none.yaml\n")
                .find("campaign.scenario: no such file: "),
            std::string::npos);
  EXPECT_EQ(error_of("campaign: {runs: [1"), f.substr(0, f.size() - 2) + ": line 1: YAML syntax error: end of sequence flow not found");
}

TEST(Campaign, RunRangesAreCheckedAgainstTheCampaign) {
  EXPECT_EQ(parse_run_ranges("0-3,7,2", 10), (std::vector<int>{0, 1, 2, 3, 7}));
  EXPECT_EQ(parse_run_ranges("9", 10), (std::vector<int>{9}));
  for (const char* bad : {"10", "3-1", "a", "1,,2", "-1", "0-", ""}) {
    EXPECT_THROW(parse_run_ranges(bad, 10), std::invalid_argument) << bad;
  }
}

// A dispersed value the loader refuses is that run's failure, with the loader's message.
TEST(Campaign, ARunWhoseValueTheLoaderRefusesIsAFailedRow) {
  const CampaignSpec spec = parse_campaign(
      campaign("  dispersions:\n    - {path: aircraft.mass_kg, uniform: {min: -20, max: -10}}\n"
               "  criteria:\n    touchdown_sink_rate_mps: {max: 1}\n"),
      kLabel);
  const RunResult r = fly_run(spec, 0);
  EXPECT_FALSE(r.pass);
  EXPECT_NE(r.error.find("paper_evtol.yaml: aircraft.mass_kg: must be > 0, got -1"), std::string::npos) << r.error;
  EXPECT_EQ(r.failed_criteria, (std::vector<std::string>{"touchdown_sink_rate_mps"}));  // not measured
  EXPECT_TRUE(std::isnan(r.metrics[0]));
  ASSERT_EQ(r.values.size(), 1u);  // the row says which value it was
  EXPECT_EQ(r.values[0].text, draw_values(spec, 0)[0].text);
  EXPECT_LT(r.values[0].number, -10.0);
}

TEST(Campaign, JudgeMissesLimitsAndUnmeasuredMetrics) {
  std::vector<double> m(metric_definitions().size(), std::nan(""));
  const std::size_t sink = static_cast<std::size_t>(metric_index("touchdown_sink_rate_mps"));
  const std::size_t soc = static_cast<std::size_t>(metric_index("final_state_of_charge"));
  std::vector<Criterion> c(2);
  c[0].metric = "touchdown_sink_rate_mps";
  c[0].metric_index = sink;
  c[0].max = 1.0;
  c[1].metric = "final_state_of_charge";
  c[1].metric_index = soc;
  c[1].min = 0.2;
  m[sink] = 0.99;
  EXPECT_EQ(judge(c, m), (std::vector<std::string>{"final_state_of_charge"}));
  m[soc] = 0.2;
  EXPECT_TRUE(judge(c, m).empty());
  m[sink] = 1.01;
  EXPECT_EQ(judge(c, m), (std::vector<std::string>{"touchdown_sink_rate_mps"}));
}

}  // namespace
}  // namespace evtol::campaign
