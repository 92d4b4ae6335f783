#pragma once
// The sim's state log (sim_core/sim/state_log.h) read back by the process tests: the
// header and the rows as numbers.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace evtol::test {

struct StateLogCsv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& n) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == n) return i;
    }
    ADD_FAILURE() << "no column " << n;
    return 0;
  }
};

inline StateLogCsv read_state_log_csv(const std::string& path) {
  StateLogCsv s;
  std::ifstream f(path);
  std::string line, cell;
  std::getline(f, line);
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) s.header.push_back(cell);
  while (std::getline(f, line)) {
    std::vector<double> r;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) r.push_back(std::stod(cell));
    s.rows.push_back(r);
  }
  return s;
}

}  // namespace evtol::test
