#include "sim_core/apps/plot_python.h"

#include <cstdlib>
#include <stdexcept>

namespace evtol::app {

std::string plot_python() {
  for (const char* p : {"python3", "/usr/bin/python3"}) {
    if (std::system((std::string(p) + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) == 0) return p;
  }
  throw std::runtime_error("--png needs python3 with matplotlib: install python3-matplotlib (deploy/bootstrap.sh does)");
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace evtol::app
