#pragma once
// The message of the ConfigError a call throws, or "(no error)".

#include <functional>
#include <string>

#include "common/config_node.h"

namespace evtol::test {

inline std::string config_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace evtol::test
