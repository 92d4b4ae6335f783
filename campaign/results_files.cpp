#include "campaign/results_files.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace evtol::campaign {
namespace {

namespace fs = std::filesystem;

std::string cell(double v) { return std::isnan(v) ? std::string() : number_text(v); }

// RFC 4180: quoted when it holds a comma or a quote; a newline becomes a space (one row a line).
std::string quoted(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + p.string());
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string trace_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run_%06d.csv", index);
  return buf;
}

// Six significant digits in the traces (they are for plots; the metrics keep every digit).
std::string short_cell(double v) {
  if (std::isnan(v)) return {};
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string trace_csv(const std::vector<TraceRow>& rows) {
  std::string s = std::string(kTraceHeader) + "\n";
  for (const TraceRow& t : rows) {
    s += short_cell(t.t_s);
    (s += ',') += t.mode;
    for (const double v : {t.height_m, t.airspeed_mps, t.climb_mps, t.pitch_rate_deg_s, t.roll_deg, t.pitch_deg, t.tilt_deg,
                           t.state_of_charge}) {
      (s += ',') += short_cell(v);
    }
    s += '\n';
  }
  return s;
}

std::string criteria_csv(const CampaignSpec& spec) {
  std::string s = "metric,min,max\n";
  for (const Criterion& c : spec.criteria) {
    s += c.metric + "," + (std::isfinite(c.min) ? number_text(c.min) : "") + "," +
         (std::isfinite(c.max) ? number_text(c.max) : "") + "\n";
  }
  return s;
}

std::string dispersions_csv(const CampaignSpec& spec) {
  std::string s = "column,distribution\n";
  for (const Dispersion& d : spec.dispersions) {
    const char* how = d.apply == Dispersion::Apply::kAdd ? " (added)" : d.apply == Dispersion::Apply::kScale ? " (factor)" : "";
    s += quoted(d.column) + "," + quoted(d.distribution.describe() + how) + "\n";
  }
  return s;
}

std::string info_csv(const CampaignSpec& spec) {
  return "key,value\nname," + spec.name + "\nruns," + std::to_string(spec.runs) + "\nseed," + std::to_string(spec.seed) +
         "\n";
}

int row_index(const std::string& line) { return std::stoi(line.substr(0, line.find(','))); }

// The rows of a runs.csv after its header.
std::vector<std::string> rows_of(const std::string& text, std::string& header) {
  std::vector<std::string> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, header);
  while (std::getline(in, line)) {
    if (!line.empty()) rows.push_back(line);
  }
  return rows;
}

}  // namespace

std::string runs_csv_header(const CampaignSpec& spec) {
  std::string h = "run,seed";
  for (const Dispersion& d : spec.dispersions) (h += ',') += quoted(d.column);
  for (const MetricDefinition& m : metric_definitions()) (h += ',') += m.name;
  return h + ",pass,failed_criteria,error";
}

std::string runs_csv_row(const RunResult& r) {
  std::string s = std::to_string(r.index);
  (s += ',') += std::to_string(r.seed);
  for (const Draw& v : r.values) (s += ',') += quoted(v.text);
  for (const double m : r.metrics) (s += ',') += cell(m);
  std::string failed;
  for (const std::string& c : r.failed_criteria) {
    if (!failed.empty()) failed += ';';
    failed += c;
  }
  return s + "," + (r.pass ? "1" : "0") + "," + quoted(failed) + "," + quoted(r.error);
}

void start_results(const std::string& dir) {
  fs::remove_all(fs::path(dir) / "traces");  // a former campaign's in the same folder
  fs::create_directories(fs::path(dir) / "traces");
}

void write_trace(const std::string& dir, const RunResult& r) {
  write_text(fs::path(dir) / "traces" / trace_name(r.index), trace_csv(r.trace));
}

void write_results(const CampaignSpec& spec, const std::vector<RunResult>& results, const std::string& dir) {
  std::map<int, const RunResult*> by_index;
  for (const RunResult& r : results) by_index[r.index] = &r;
  std::string csv = runs_csv_header(spec) + "\n";
  for (const auto& [index, r] : by_index) csv += runs_csv_row(*r) + "\n";
  write_text(fs::path(dir) / "runs.csv", csv);
  write_text(fs::path(dir) / "criteria.csv", criteria_csv(spec));
  write_text(fs::path(dir) / "dispersions.csv", dispersions_csv(spec));
  write_text(fs::path(dir) / "info.csv", info_csv(spec));
  write_text(fs::path(dir) / "campaign.yaml", spec.text);
}

int merge_results(const std::vector<std::string>& shards, const std::string& out) {
  if (shards.empty()) throw std::runtime_error("no shard folders to merge");
  for (const std::string& shard : shards) {
    if (fs::weakly_canonical(shard) == fs::weakly_canonical(out)) {
      throw std::runtime_error("--out " + out + " is one of the shards: merge into a folder of its own");
    }
  }
  const char* same[] = {"campaign.yaml", "criteria.csv", "dispersions.csv", "info.csv"};
  std::map<std::string, std::string> first;
  for (const char* f : same) first[f] = read_text(fs::path(shards.front()) / f);
  std::string header;
  std::map<int, std::pair<std::string, std::string>> rows;  // index -> (row, shard)
  for (const std::string& shard : shards) {
    for (const char* f : same) {
      if (read_text(fs::path(shard) / f) != first[f]) {
        throw std::runtime_error(shard + "/" + f + " differs from " + shards.front() + "/" + f +
                                 ": the shards are not of the same campaign file");
      }
    }
    std::string h;
    for (const std::string& row : rows_of(read_text(fs::path(shard) / "runs.csv"), h)) {
      const int index = row_index(row);
      const auto it = rows.find(index);
      if (it != rows.end() && it->second.first != row) {
        throw std::runtime_error("run " + std::to_string(index) + " differs between " + it->second.second + " and " + shard);
      }
      rows[index] = {row, shard};
    }
    if (header.empty()) header = h;
    if (h != header) throw std::runtime_error(shard + "/runs.csv: its columns differ from " + shards.front() + "'s");
  }
  fs::remove_all(fs::path(out) / "traces");
  fs::create_directories(fs::path(out) / "traces");
  std::string csv = header + "\n";
  for (const auto& [index, row] : rows) {
    csv += row.first + "\n";
    const fs::path from = fs::path(row.second) / "traces" / trace_name(index);
    if (fs::exists(from)) write_text(fs::path(out) / "traces" / trace_name(index), read_text(from));
  }
  write_text(fs::path(out) / "runs.csv", csv);
  for (const char* f : same) write_text(fs::path(out) / f, first[f]);
  return static_cast<int>(rows.size());
}

}  // namespace evtol::campaign
