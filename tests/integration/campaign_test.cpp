// evtol_campaign as a user runs it (issue 26, item 5): the 20-run hover-hop campaign
// (config/campaigns/hover_hop_wind.yaml) on two threads, its rows and their values against
// the file's distributions, a run flown again alone giving its row byte for byte, the report
// opened in headless Chromium (every image decoded); shards merged into what the whole gives.
// Runs of the hover hop take about 2.5 s of one core each.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "campaign/campaign_spec.h"
#include "campaign/distribution.h"
#include "support/data_file.h"
#include "support/process.h"

namespace evtol::campaign {
namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path path;
  Dir() {
    char t[] = "/tmp/evtol_campaign_test.XXXXXX";
    path = mkdtemp(t);
  }
  ~Dir() { fs::remove_all(path); }
  std::string operator/(const std::string& s) const { return (path / s).string(); }
};

// The program with `args`; its exit status (its output in `log`).
int campaign(const std::vector<std::string>& args, const std::string& log, double timeout_s = 280.0) {
  std::vector<std::string> argv{EVTOL_CAMPAIGN_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  test::Process p(argv, log);
  const int rc = p.wait(timeout_s);
  if (rc < 0) ADD_FAILURE() << "evtol_campaign did not finish in " << timeout_s << " s:\n" << p.log();
  return rc;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

// Cells of a row (no quoted commas in these columns before `error`).
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream s(row);
  std::string c;
  while (std::getline(s, c, ',')) out.push_back(c);
  return out;
}

const std::string kHop = test::source_path("config/campaigns/hover_hop_wind.yaml");

TEST(CampaignProgram, TheHoverHopCampaignGivesARowPerRunInsideItsDistributionsAndAReport) {
  Dir d;
  const int rc = campaign({"run", kHop, "--threads", "2", "--out", d / "all"}, d / "all.log");
  ASSERT_TRUE(rc == 0 || rc == 1) << test::read_file(d / "all.log");  // 1: a run missed a criterion
  const CampaignSpec spec = load_campaign_file(kHop);
  const auto rows = lines(test::read_file(d / "all/runs.csv"));
  ASSERT_EQ(rows.size(), 21u);
  const auto header = cells(rows[0]);
  ASSERT_GE(header.size(), 2 + spec.dispersions.size());
  EXPECT_EQ(header[0], "run");
  EXPECT_EQ(header[1], "seed");
  int failed = 0;
  for (int i = 0; i < 20; ++i) {
    const auto c = cells(rows[static_cast<std::size_t>(i) + 1]);
    ASSERT_GE(c.size(), header.size() - 1) << rows[static_cast<std::size_t>(i) + 1];
    EXPECT_EQ(c[0], std::to_string(i));
    EXPECT_EQ(c[1], std::to_string(run_seed(spec.seed, static_cast<std::uint64_t>(i))));
    for (std::size_t k = 0; k < spec.dispersions.size(); ++k) {
      const Dispersion& disp = spec.dispersions[k];
      EXPECT_EQ(header[2 + k], disp.column);
      const double v = std::stod(c[2 + k]);
      const Distribution& dist = disp.distribution;
      if (disp.apply == Dispersion::Apply::kAdd) {  // the mass: the file's 2000 kg plus the draw
        EXPECT_GE(v, 2000.0 + dist.min) << disp.column << " run " << i;
        EXPECT_LE(v, 2000.0 + dist.max) << disp.column << " run " << i;
      } else if (dist.kind == Distribution::Kind::kSeed) {
        EXPECT_EQ(v, std::floor(v));
        EXPECT_GE(v, 0.0);
      } else {
        EXPECT_GE(v, dist.min) << disp.column << " run " << i;
        EXPECT_LE(v, dist.max) << disp.column << " run " << i;
      }
    }
    if (c[header.size() - 3] != "1") ++failed;
    EXPECT_TRUE(fs::exists(d / ("all/traces/run_0000" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ".csv")));
  }
  EXPECT_EQ(rc, failed ? 1 : 0);
  // Run 7 flown again alone, on one thread: its row byte for byte.
  ASSERT_GE(campaign({"run", kHop, "--runs", "7", "--threads", "1", "--no-report", "--out", d / "seven"}, d / "seven.log"), 0);
  const auto again = lines(test::read_file(d / "seven/runs.csv"));
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0], rows[0]);
  EXPECT_EQ(again[1], rows[8]);
  EXPECT_EQ(test::read_file(d / "seven/traces/run_000007.csv"), test::read_file(d / "all/traces/run_000007.csv"));
  // The report in headless Chromium: the page loads and every image decodes with a size.
  ASSERT_TRUE(fs::exists("/usr/bin/chromium") && fs::exists("/usr/bin/chromedriver"))
      << "chromium and chromium-driver are not installed (deploy/bootstrap.sh installs them)";
  ASSERT_TRUE(fs::exists(d / "all/report.html"));
  test::Process page({"/usr/bin/python3", test::source_path("tests/peers/campaign_report_check.py"), d / "all/report.html",
                      d / "page.json", "60"},
                     d / "page.log");
  EXPECT_EQ(page.wait(120.0), 0) << page.log() << test::read_file(d / "page.json");
  const std::string json = test::read_file(d / "page.json");
  EXPECT_NE(json.find("\"title\": \"campaign hover_hop_wind\""), std::string::npos) << json;
  // One histogram per criterion, the worst runs' histories and the dispersions.
  for (const Criterion& c : spec.criteria) {
    EXPECT_NE(json.find("\"plots/criterion_" + c.metric + ".png\""), std::string::npos) << c.metric << json;
  }
  EXPECT_NE(json.find("\"plots/worst_runs.png\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"plots/dispersions.png\""), std::string::npos) << json;
}

// Shards run apart (as a Slurm array or GNU parallel would) and merged: the CSV, the traces
// and the report byte for byte what the whole campaign gives. A 4-run copy of the hover hop.
TEST(CampaignProgram, ShardsMergedAreTheWholeCampaignByteForByte) {
  Dir d;
  std::string text = test::read_file(kHop);
  text.replace(text.find("runs: 20"), 8, "runs: 4");
  for (std::size_t at = text.find("../"); at != std::string::npos; at = text.find("../", at)) {
    text.replace(at, 3, test::source_path("config/"));
  }
  const std::string file = d / "hop4.yaml";
  {
    std::ofstream f(file);
    f << text;
  }
  ASSERT_GE(campaign({"run", file, "--threads", "2", "--out", d / "whole"}, d / "whole.log"), 0);
  ASSERT_GE(campaign({"run", file, "--runs", "0,2", "--threads", "1", "--no-report", "--out", d / "a"}, d / "a.log"), 0);
  ASSERT_GE(campaign({"run", file, "--runs", "1,3", "--threads", "1", "--no-report", "--out", d / "b"}, d / "b.log"), 0);
  ASSERT_EQ(campaign({"merge", d / "b", d / "a", "--out", d / "merged"}, d / "merge.log"), 0)
      << test::read_file(d / "merge.log");
  const std::string whole = test::read_file(d / "whole/runs.csv");
  EXPECT_EQ(lines(whole).size(), 5u);
  EXPECT_EQ(test::read_file(d / "merged/runs.csv"), whole);
  for (const char* f : {"report.html", "criteria.csv", "dispersions.csv", "info.csv", "campaign.yaml",
                        "traces/run_000001.csv", "plots/worst_runs.png", "plots/criterion_touchdown_sink_rate_mps.png"}) {
    EXPECT_EQ(test::read_file(d / (std::string("merged/") + f)), test::read_file(d / (std::string("whole/") + f))) << f;
  }
  // Into one of its own shards: refused before anything is written.
  EXPECT_EQ(campaign({"merge", d / "a", d / "b", "--out", d / "a"}, d / "self.log", 60.0), 2);
  EXPECT_NE(test::read_file(d / "self.log").find("is one of the shards"), std::string::npos) << test::read_file(d / "self.log");
  EXPECT_TRUE(fs::exists(d / "a/traces/run_000002.csv"));
  // A shard of another campaign file is refused, naming both folders.
  {
    std::ofstream f(d / "a/campaign.yaml", std::ios::app);
    f << "# changed\n";
  }
  EXPECT_EQ(campaign({"merge", d / "b", d / "a", "--out", d / "bad"}, d / "bad.log", 60.0) , 2);
  EXPECT_NE(test::read_file(d / "bad.log").find("a/campaign.yaml differs from " + d / "b/campaign.yaml"),
            std::string::npos)
      << test::read_file(d / "bad.log");
}

TEST(CampaignProgram, ABadCampaignFileIsRefusedWithItsKeyAndLine) {
  Dir d;
  const std::string file = d / "bad.yaml";
  {
    std::ofstream f(file);
    f << "campaign:\n  name: bad\n  scenario: " << test::source_path("config/scenarios/paper_ground.yaml")
      << "\n  controller: " << test::source_path("config/controllers/paper_evtol_stub.yaml")
      << "\n  mission: " << test::source_path("config/missions/hover_hop.yaml")
      << "\n  runs: 2\n  seed: 1\n  max_s: 60\n  dispersions:\n    - {path: aircraft.mass_kgs, uniform: {min: 0, max: 1}}\n";
  }
  const int rc = campaign({"run", file, "--out", d / "out"}, d / "log", 60.0);
  EXPECT_EQ(rc, 2);
  const std::string log = test::read_file(d / "log");
  EXPECT_NE(log.find(file + ": campaign.dispersions[0].path: no key 'mass_kgs' under 'aircraft' (there: name, "),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("paper_evtol.yaml (line 10)"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
}  // namespace evtol::campaign
