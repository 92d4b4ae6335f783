// The C library's words for the last system call's error (errno), for messages that say why
// a device, socket or terminal could not be opened or used.
#pragma once

#include <cerrno>
#include <cstring>
#include <string>

namespace evtol {

inline std::string errno_text() { return std::strerror(errno); }

}  // namespace evtol
