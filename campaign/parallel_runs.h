#pragma once
// A campaign's runs on `threads` worker threads (0: every core the machine reports), each
// run independent of the others and of the thread that flies it (fly_run takes the
// campaign and the index alone), so the results do not depend on the thread count.
// `on_done` is called once per finished run, from the worker, one call at a time; it may
// take what it wants of the result (its trace, written out and released).

#include <functional>
#include <vector>

#include "campaign/campaign_run.h"

namespace evtol::campaign {

// Results in the order of `indices`.
std::vector<RunResult> run_parallel(const CampaignSpec& spec, const std::vector<int>& indices, int threads,
                                    const std::function<void(RunResult&, int done, int total)>& on_done = {});

// A list of run indices: "A-B" (inclusive), "N", or several joined by commas; sorted, each
// once, all below `runs`. Throws std::invalid_argument saying what is wrong.
std::vector<int> parse_run_ranges(const std::string& text, int runs);

}  // namespace evtol::campaign
