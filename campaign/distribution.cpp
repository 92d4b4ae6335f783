#include "campaign/distribution.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace evtol::campaign {
namespace {

std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double parse_number(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::numeric_limits<double>::quiet_NaN();
  return v;
}

// Truncated normals are drawn again until inside; the bounds are checked to hold at least
// 0.1 % of the distribution, so this cap is never reached by a file that loaded.
constexpr int kMaxRedraws = 100000;

}  // namespace

bool Distribution::numeric() const {
  if (kind != Kind::kChoice) return true;
  for (const std::string& c : choices) {
    if (std::isnan(parse_number(c))) return false;
  }
  return true;
}

std::string Distribution::describe() const {
  switch (kind) {
    case Kind::kUniform: return "uniform " + number_text(min) + " .. " + number_text(max);
    case Kind::kNormal: {
      std::string s = "normal " + number_text(mean) + " +- " + number_text(sigma);
      if (std::isfinite(min) || std::isfinite(max)) {
        s += " in " + (std::isfinite(min) ? number_text(min) : std::string("-inf")) + " .. " +
             (std::isfinite(max) ? number_text(max) : std::string("inf"));
      }
      return s;
    }
    case Kind::kChoice: {
      std::string s = "one of";
      for (const std::string& c : choices) s += " " + c;
      return s;
    }
    case Kind::kSeed: return "a seed of its own";
  }
  return "?";
}

Distribution read_distribution(MapReader& entry) {
  Distribution d;
  const auto uniform = entry.optional("uniform"), normal = entry.optional("normal"), choice = entry.optional("choice"),
             seed = entry.optional("seed");
  const int given = int(uniform.has_value()) + int(normal.has_value()) + int(choice.has_value()) + int(seed.has_value());
  if (given != 1) {
    entry.node().fail(std::string(given ? "more than one" : "no") +
                      " distribution: give exactly one of uniform: {min, max}, normal: {mean, sigma[, min, max]}, "
                      "choice: [values], seed: {}");
  }
  if (uniform) {
    MapReader u(*uniform);
    d.kind = Distribution::Kind::kUniform;
    d.min = u.required_double("min");
    d.max = u.required_double("max");
    if (!(d.max >= d.min)) u.required("max").fail("must be >= min (" + number_text(d.min) + ")");
    u.finish();
  } else if (normal) {
    MapReader n(*normal);
    d.kind = Distribution::Kind::kNormal;
    d.mean = n.required_double("mean");
    d.sigma = n.positive("sigma");
    d.min = -std::numeric_limits<double>::infinity();
    d.max = std::numeric_limits<double>::infinity();
    if (const auto lo = n.optional("min")) d.min = lo->as_double();
    if (const auto hi = n.optional("max")) d.max = hi->as_double();
    if (!(d.max > d.min)) n.required("max").fail("must be > min (" + number_text(d.min) + ")");
    // At least 0.1 % of the normal inside the bounds: Phi(b) - Phi(a) >= 1e-3.
    const auto phi = [&](double x) { return 0.5 * std::erfc(-(x - d.mean) / (d.sigma * std::sqrt(2.0))); };
    if (phi(d.max) - phi(d.min) < 1e-3) {
      n.node().fail("the bounds " + number_text(d.min) + " .. " + number_text(d.max) + " hold under 0.1 % of normal " +
                    number_text(d.mean) + " +- " + number_text(d.sigma) + "; widen them or move the mean");
    }
    n.finish();
  } else if (choice) {
    d.kind = Distribution::Kind::kChoice;
    if (!choice->is_sequence() || choice->elements().empty()) choice->fail("expected a list of one or more values");
    for (const ConfigNode& c : choice->elements()) {
      if (!c.raw().IsScalar()) c.fail("expected a scalar (a number or a word)");
      d.choices.push_back(c.as_string());
    }
  } else {
    d.kind = Distribution::Kind::kSeed;
    if (!seed->is_null() && !(seed->is_map() && seed->raw().size() == 0)) seed->fail("expected {} (a seed takes no parameters)");
  }
  return d;
}

Draw draw(const Distribution& d, Random& rng) {
  Draw out;
  switch (d.kind) {
    case Distribution::Kind::kUniform: out.number = d.min + (d.max - d.min) * rng.uniform(); break;
    case Distribution::Kind::kNormal: {
      double x = d.mean + d.sigma * rng.normal();
      for (int k = 0; k < kMaxRedraws && !(x >= d.min && x <= d.max); ++k) x = d.mean + d.sigma * rng.normal();
      out.number = std::min(std::max(x, d.min), d.max);
      break;
    }
    case Distribution::Kind::kChoice: {
      const auto n = static_cast<std::uint64_t>(d.choices.size());
      // Lemire's multiply-shift would do; the modulo's bias is 2^-64 n, far below any use here.
      out.text = d.choices[static_cast<std::size_t>(rng.next_u64() % n)];
      out.number = parse_number(out.text);
      return out;
    }
    case Distribution::Kind::kSeed: out.number = static_cast<double>(rng.next_u64() >> 33); break;
  }
  out.text = number_text(out.number);
  return out;
}

std::string number_text(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t index) { return mix64(mix64(campaign_seed) ^ index); }

std::uint64_t stream_seed(std::uint64_t run, std::uint64_t k) { return mix64(run ^ mix64(k + 1)); }

}  // namespace evtol::campaign
