// evtol_campaign: campaigns of dispersed flights (docs/campaigns.md).
//
//   evtol_campaign run FILE [--runs LIST] [--out DIR] [--threads N] [--no-report]
//   evtol_campaign merge DIR... --out DIR [--no-report]
//   evtol_campaign report DIR
// Runs are independent and addressed by index, so shards of one campaign run anywhere
// (--runs 0-99 here, --runs 100-199 there) merge into what the whole campaign gives.
// Exit 0: every run passed; 1: a run failed; 2: bad input; 3: the report could not be drawn.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "campaign/campaign_spec.h"
#include "campaign/parallel_runs.h"
#include "campaign/results_files.h"
#include "common/cli.h"
#include "common/program_info.h"
#include "sim_core/apps/plot_python.h"

namespace {

namespace cmp = evtol::campaign;

constexpr const char* kFooter =
    "Exit codes: 0 every run passed; 1 a run failed (its row says why); 2 bad input (a bad campaign file names its "
    "key and line); 3 the report could not be drawn (python3-matplotlib). The folder holds runs.csv (a row per run), "
    "traces/, and report.html with its plots/.";

// The report: tools/plots/campaign_report.py over the folder's files.
int draw_report(const std::string& dir) {
  try {
    const std::string script = (evtol::program::data_dir() / "tools/plots/campaign_report.py").string();
    const std::string cmd = evtol::app::plot_python() + " " + evtol::app::shell_quote(script) + " " +
                            evtol::app::shell_quote(dir);
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error(script + " failed on " + dir);
  } catch (const std::exception& e) {
    std::cerr << "evtol_campaign: report: " << e.what() << "\n";
    return 3;
  }
  std::printf("report: %s/report.html\n", dir.c_str());
  return 0;
}

// On a terminal a bar redrawn in place; otherwise (a log, a batch job) a line per run.
class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(isatty(STDERR_FILENO) != 0), start_(Clock::now()) {}
  void done(const cmp::RunResult& r, int done) {
    if (!r.pass) ++failed_;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = done > 0 ? elapsed / done * (total_ - done) : 0.0;
    if (!tty_) {
      std::fprintf(stderr, "run %d: %s%s%s (%d/%d)\n", r.index, r.pass ? "pass" : "FAIL",
                   r.error.empty() ? "" : ": ", r.error.c_str(), done, total_);
      return;
    }
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(stderr, "\r[%s] %d/%d runs, %d failed, %02d:%02d left ", bar.c_str(), done, total_, failed_,
                 static_cast<int>(left) / 60, static_cast<int>(left) % 60);
    if (done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }
  int failed() const { return failed_; }

 private:
  using Clock = std::chrono::steady_clock;
  int total_, failed_ = 0;
  bool tty_;
  Clock::time_point start_;
};

struct RunArgs {
  std::string file, runs, out;
  int threads = 0;
  bool no_report = false;
};

int run(const RunArgs& a) {
  cmp::CampaignSpec spec;
  std::vector<int> indices;
  try {
    spec = cmp::load_campaign_file(a.file);
    if (a.runs.empty()) {
      for (int i = 0; i < spec.runs; ++i) indices.push_back(i);
    } else {
      try {
        indices = cmp::parse_run_ranges(a.runs, spec.runs);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--runs: ") + e.what());
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "evtol_campaign: " << e.what() << "\n";
    return 2;
  }
  const std::string out = a.out.empty() ? "out/campaigns/" + spec.name : a.out;
  try {
    cmp::start_results(out);
  } catch (const std::exception& e) {
    std::cerr << "evtol_campaign: " << out << ": " << e.what() << "\n";
    return 2;
  }
  std::printf("campaign %s: %zu of %d runs -> %s\n", spec.name.c_str(), indices.size(), spec.runs, out.c_str());
  std::fflush(stdout);
  Progress progress(static_cast<int>(indices.size()));
  std::string write_error;
  const auto results = cmp::run_parallel(spec, indices, a.threads, [&](cmp::RunResult& r, int done, int) {
    try {
      cmp::write_trace(out, r);
    } catch (const std::exception& e) {
      write_error = e.what();
    }
    r.trace = {};  // written: a long campaign keeps no histories in memory
    progress.done(r, done);
  });
  try {
    if (!write_error.empty()) throw std::runtime_error(write_error);
    cmp::write_results(spec, results, out);
  } catch (const std::exception& e) {
    std::cerr << "evtol_campaign: " << e.what() << "\n";
    return 2;
  }
  std::printf("%zu runs, %d failed: %s/runs.csv\n", results.size(), progress.failed(), out.c_str());
  if (!a.no_report) {
    if (const int rc = draw_report(out)) return rc;
  }
  return progress.failed() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  cli::App app("evtol_campaign",
               "Campaigns of dispersed flights: runs a campaign file's flights in parallel in process (the stub against "
               "the simulation), judges each against the file's criteria, writes a CSV row per run and an HTML "
               "report; merges shards of a campaign run apart.",
               kFooter);
  app.require_subcommand(0, 1);
  RunArgs r;
  CLI::App* run_cmd = app.add_subcommand("run", "fly a campaign file's runs (all, or --runs) into a folder");
  run_cmd->add_option("file", r.file, "the campaign (config/campaigns/*.yaml)")->required()->type_name("FILE");
  run_cmd->add_option("--runs", r.runs, "which runs: A-B, N, or a comma-separated list (default: all)")
      ->type_name("LIST");
  run_cmd->add_option("--out", r.out, "the output folder (default out/campaigns/<name>)")->type_name("DIR");
  run_cmd->add_option("--threads", r.threads, "worker threads (default 0: every core)")
      ->transform(cli::integer<int>(0, 4096))
      ->type_name("N");
  run_cmd->add_flag("--no-report", r.no_report, "write the CSV and traces only (a shard to merge later)");
  std::vector<std::string> shards;
  std::string merge_out;
  bool merge_no_report = false;
  CLI::App* merge_cmd = app.add_subcommand("merge", "merge the folders of a campaign's shards into one");
  merge_cmd->add_option("dirs", shards, "the shards' folders")->required()->type_name("DIR...");
  merge_cmd->add_option("--out", merge_out, "the merged folder")->required()->type_name("DIR");
  merge_cmd->add_flag("--no-report", merge_no_report, "merge the files only");
  std::string report_dir;
  CLI::App* report_cmd = app.add_subcommand("report", "draw a campaign folder's report again");
  report_cmd->add_option("dir", report_dir, "the campaign's folder")->required()->type_name("DIR");
  app.parse_or_exit(argc, argv);
  if (run_cmd->parsed()) return run(r);
  if (merge_cmd->parsed()) {
    try {
      const int n = cmp::merge_results(shards, merge_out);
      std::printf("%d runs merged: %s/runs.csv\n", n, merge_out.c_str());
    } catch (const std::exception& e) {
      std::cerr << "evtol_campaign: merge: " << e.what() << "\n";
      return 2;
    }
    return merge_no_report ? 0 : draw_report(merge_out);
  }
  if (report_cmd->parsed()) return draw_report(report_dir);
  app.fail("give a command: run, merge or report");
}
