#include "io_adapters/monitor/json.h"

#include <nlohmann/json.hpp>

namespace evtol::monitor {

std::string json_string(std::string_view s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string json_number(double v) { return nlohmann::json(v).dump(); }

}  // namespace evtol::monitor
