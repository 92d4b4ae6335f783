#pragma once
// How a campaign draws one dispersed value (campaign file, `dispersions`):
//   uniform: {min: A, max: B}                 A <= x < B
//   normal: {mean: M, sigma: S}               optionally truncated: {..., min: A, max: B}
//                                             (drawn again until inside; either bound alone)
//   choice: [a, b, c]                         one of the scalars, each equally likely
//   seed: {}                                  a whole number 0 .. 2^31 - 1 (a noise or
//                                             turbulence seed of its own for each run)
// Draws come from the project's generator (sim_core/math/random.h), so a value depends on
// its stream's seed alone, bit for bit on every platform.

#include <cstdint>
#include <string>
#include <vector>

#include "common/config_node.h"
#include "sim_core/math/random.h"

namespace evtol::campaign {

struct Distribution {
  enum class Kind { kUniform, kNormal, kChoice, kSeed } kind = Kind::kUniform;
  double min = 0.0, max = 0.0;       // uniform; the normal's truncation (+-inf: none)
  double mean = 0.0, sigma = 0.0;    // normal
  std::vector<std::string> choices;  // choice: the scalars' text
  bool numeric() const;              // every value it gives is a number
  std::string describe() const;      // "uniform 0..8", for the report
};

struct Draw {
  std::string text;   // as written into the document and the CSV
  double number = 0;  // NaN unless the value is a number
};

// The distribution given by the one of uniform/normal/choice/seed that `entry` holds
// (ConfigError naming the campaign file, key and line otherwise). Reads only those keys.
Distribution read_distribution(MapReader& entry);

Draw draw(const Distribution& d, Random& rng);

// A number as the campaign writes it: the shortest text that reads back as the same double.
std::string number_text(double v);

// Seeds of the independent streams: run `index` of a campaign with seed `campaign_seed`,
// and stream `k` of a run (each dispersion draws from its own, so adding one leaves the
// others' values as they were). Both splitmix64's finaliser (Steele et al. 2014).
std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t index);
std::uint64_t stream_seed(std::uint64_t run_seed, std::uint64_t k);

}  // namespace evtol::campaign
