// A number as error messages print it: printf's %g (six significant digits), the form every
// reader's message uses, so "expected <= 400" reads the same from each file.
#pragma once

#include <cstdio>
#include <string>

namespace evtol {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace evtol
