#include "campaign/parallel_runs.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace evtol::campaign {

std::vector<RunResult> run_parallel(const CampaignSpec& spec, const std::vector<int>& indices, int threads,
                                    const std::function<void(RunResult&, int done, int total)>& on_done) {
  std::vector<RunResult> results(indices.size());
  const int total = static_cast<int>(indices.size());
  int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  n = std::max(1, std::min(n, total));
  std::atomic<std::size_t> next{0};
  std::mutex report;
  int done = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < indices.size(); i = next++) {
      results[i] = fly_run(spec, indices[i]);
      if (on_done) {
        const std::lock_guard<std::mutex> lock(report);
        on_done(results[i], ++done, total);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return results;
}

std::vector<int> parse_run_ranges(const std::string& text, int runs) {
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("'" + text + "': " + why + " (expected A-B, N or a comma-separated list of them, below " +
                                std::to_string(runs) + ")");
  };
  auto number = [&](const std::string& s) {
    int v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || v < 0) bad("'" + s + "' is not a run index");
    if (v >= runs) bad("run " + s + " is not in the campaign's " + std::to_string(runs) + " runs");
    return v;
  };
  std::set<int> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    const std::size_t dash = part.find('-');
    if (dash == std::string::npos) {
      out.insert(number(part));
    } else {
      const int a = number(part.substr(0, dash)), b = number(part.substr(dash + 1));
      if (b < a) bad("the range " + part + " runs backwards");
      for (int i = a; i <= b; ++i) out.insert(i);
    }
    start = comma + 1;
  }
  return {out.begin(), out.end()};
}

}  // namespace evtol::campaign
