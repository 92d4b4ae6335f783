#pragma once
// Reading the JSON the independent peers write (tests/peers/*): the file, a number after
// a key (optionally inside an object), a flat list of integers. The peers write plain
// numbers and flat lists, so a search is enough; a missing key is a test failure.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace evtol::test {

inline std::string read_text_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The number after "key": (after "within" first, if given).
inline double peer_number(const std::string& json, const std::string& key, const std::string& within = "") {
  std::size_t from = 0;
  if (!within.empty()) {
    from = json.find("\"" + within + "\"");
    if (from == std::string::npos) {
      ADD_FAILURE() << "no " << within << " in the peer's output";
      return NAN;
    }
  }
  const std::size_t k = json.find("\"" + key + "\":", from);
  if (k == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in the peer's output";
    return NAN;
  }
  return std::stod(json.substr(k + key.size() + 3));
}

// The integers of "key": [a, b, ...].
inline std::vector<long> peer_list(const std::string& json, const std::string& key) {
  std::vector<long> out;
  const std::size_t k = json.find("\"" + key + "\": [");
  if (k == std::string::npos) {
    ADD_FAILURE() << "no list " << key << " in the peer's output";
    return out;
  }
  const std::size_t a = k + key.size() + 5;
  std::stringstream items(json.substr(a, json.find(']', a) - a));
  for (std::string cell; std::getline(items, cell, ',');) out.push_back(std::stol(cell));
  return out;
}

}  // namespace evtol::test
