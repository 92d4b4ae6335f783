// The source tree's root, absolute (tests/CMakeLists.txt defines EVTOL_SOURCE_DIR), so
// tests find config/ and ../shared from any working directory. One definition for every
// test file: the test executables compile as unity batches, where a per-file copy would
// be defined twice.
#pragma once

#include <string>

namespace evtol {

inline const std::string kSource = EVTOL_SOURCE_DIR;

}  // namespace evtol
