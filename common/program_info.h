#pragma once
// What every program of the project says about itself, and where it finds its data.
// A leaf library (no DDS, sockets or clocks): physics apps, nodes and the DDS contract
// library all use it.
#include <filesystem>
#include <string>
#include <string_view>

namespace evtol::program {

// The project's version (CMakeLists.txt `project(... VERSION)`, the one place it is set).
std::string version();

// The git commit the build came from (short hash, "-dirty" when the tree had changes), or
// empty when built outside a git checkout (a source tarball, a .deb build).
std::string git_commit();

// "<program> <version> (git <commit>)", or without the parenthesis when the commit is unknown.
std::string version_line(std::string_view program);

// The folder that holds the shipped data (config/, tools/plots/): $EVTOL_DATA_DIR when set;
// else <folder of the executable>/../share/evtol when it holds config/ (an installed
// package); else the source tree the program was built from (a build tree).
std::filesystem::path data_dir();

// Sets spdlog's level from a --log-level value (trace, debug, info, warn, error, critical,
// off). Returns the error for a bad name ("--log-level: expected ..., got 'x'"), empty when
// set: spdlog's own from_str answers "off" to any name it does not know, so a typo would
// silence the program.
std::string set_log_level(const std::string& name);

}  // namespace evtol::program
