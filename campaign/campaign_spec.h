#pragma once
// A campaign file (config/campaigns/*.yaml; docs/campaigns.md): which flight, how many
// runs, what is dispersed and what each run must meet. Keys are required unless marked;
// paths are relative to the campaign file.
//
//   campaign:
//     name: hover_hop_wind
//     scenario: ../scenarios/paper_ground.yaml
//     controller: ../controllers/paper_evtol_stub.yaml
//     mission: ../missions/hover_hop.yaml
//     runs: 20
//     seed: 1                    # the campaign's: run i's values depend on (seed, i) alone
//     max_s: 120                 # sim time after which an unfinished mission fails
//     set:                       # optional: fixed changes before the dispersions
//       scenario.wind_ned_mps: null          #   null removes the key
//       scenario.wind: {mean: {...}}         #   a value replaces (or adds) it
//     dispersions:               # optional
//       - {path: scenario.wind.mean.speed_mps, uniform: {min: 0, max: 8}}
//       - {path: aircraft.mass_kg, normal: {mean: 0, sigma: 20, min: -40, max: 40}, apply: add}
//       - {path: scenario.seed, seed: {}}
//       - {cg_shift_body_m: {x: {normal: {mean: 0, sigma: 0.03}}, z: {uniform: {min: -0.02, max: 0.02}}}}
//     criteria:                  # optional: metric: {min: A, max: B} (either or both)
//       touchdown_sink_rate_mps: {max: 1.0}
//
// A key path (key_path.h) starts with the document it changes: scenario (the scenario
// file), aircraft and sensors (the files the scenario names), mission. apply: set (default;
// the drawn value replaces the file's), add (added to the file's number) or scale
// (multiplies it). cg_shift_body_m moves the centre of gravity (aircraft/cg_shift.h), per
// axis (x, y, z; body axes, m). The metrics: flight_metrics.h.
//
// Loading checks everything it can without flying: each key path is there (after `set`),
// each value a dispersion changes is a scalar (a number for add and scale), each metric
// known. Errors name the campaign file, its key and line, and what was expected.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "campaign/distribution.h"
#include "campaign/key_path.h"

namespace evtol::campaign {

struct FixedValue {
  KeyPath path;
  bool remove = false;
  std::string yaml;  // the value as YAML text (parsed again for each run: no node shared between threads)
};

struct Dispersion {
  enum class Target { kPath, kCgShiftX, kCgShiftY, kCgShiftZ } target = Target::kPath;
  std::optional<KeyPath> path;  // kPath
  enum class Apply { kSet, kAdd, kScale } apply = Apply::kSet;
  Distribution distribution;
  std::string column;  // the CSV column: the key path, or cg_shift_body_m.x|y|z
};

struct Criterion {
  std::string metric;
  std::size_t metric_index = 0;  // into metric_definitions()
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

struct CampaignSpec {
  std::string file, text;  // the campaign file and its text as read
  std::string name;
  std::string scenario_file, controller_file, mission_file;
  int runs = 0;
  std::uint64_t seed = 0;
  double max_s = 0.0;
  std::vector<FixedValue> set;
  std::vector<Dispersion> dispersions;
  std::vector<Criterion> criteria;
};

// Throws ConfigError.
CampaignSpec load_campaign_file(const std::string& path);
// The same from text (tests, fuzzing); `file_label` stands for its path.
CampaignSpec parse_campaign(const std::string& text, const std::string& file_label);

}  // namespace evtol::campaign
