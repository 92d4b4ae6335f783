#pragma once
// What a campaign writes into its output folder, and the merge of shards' folders:
//   runs.csv         one row per run, by index: run, seed, each dispersed value (column: its
//                    key path), each metric (flight_metrics.h; empty: not measured), pass
//                    (1/0), failed_criteria (';'-separated), error (why the flight failed)
//   criteria.csv     metric, min, max (empty: no limit that side)
//   dispersions.csv  column, distribution (as the report describes it)
//   info.csv         name, runs (the whole campaign's), seed
//   campaign.yaml    the campaign file as it was read
//   traces/run_NNNNNN.csv   each run's time history (kTraceHeader), 10 rows a second
// Every file is written by one function from the run's results alone, so a folder merged
// from shards is byte for byte the folder of the whole campaign run at once (the report,
// tools/plots/campaign_report.py, is drawn from these files).

#include <string>
#include <vector>

#include "campaign/campaign_run.h"
#include "campaign/campaign_spec.h"

namespace evtol::campaign {

std::string runs_csv_header(const CampaignSpec& spec);
std::string runs_csv_row(const RunResult& r);

// Before a campaign's runs: creates `dir` and empties its traces/ (a former campaign's).
void start_results(const std::string& dir);
// A run's time history, as soon as it has flown (so a long campaign keeps no traces in memory).
void write_trace(const std::string& dir, const RunResult& r);
// Every other file above for `results` (any subset of the runs). Throws std::runtime_error
// naming a file it cannot write.
void write_results(const CampaignSpec& spec, const std::vector<RunResult>& results, const std::string& dir);

// Merges shard folders into `out`: the same campaign file in each (else an error naming the
// two folders), rows by run index (a run in two shards must be the same row), traces
// copied. Returns the number of runs merged. Throws std::runtime_error.
int merge_results(const std::vector<std::string>& shards, const std::string& out);

}  // namespace evtol::campaign
