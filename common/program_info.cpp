#include "common/program_info.h"

#include <cstdlib>
#include <iostream>
#include <system_error>

#include <spdlog/spdlog.h>

#include "evtol/build_info.h"  // generated: kVersion, kGitCommit, kSourceDir

namespace evtol::program {

std::string version() { return build_info::kVersion; }

std::string git_commit() { return build_info::kGitCommit; }

std::string version_line(std::string_view program) {
  std::string line = std::string(program) + " " + version();
  if (!git_commit().empty()) line += " (git " + git_commit() + ")";
  return line;
}

std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("EVTOL_DATA_DIR"); env && *env) return fs::path(env);
  std::error_code ec;
  // Linux: the running executable, whatever the working directory or argv[0].
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "evtol";
    if (fs::is_directory(installed / "config", ec)) return installed;
  }
  return fs::path(build_info::kSourceDir);
}

std::string set_log_level(const std::string& name) {
  for (const char* known : {"trace", "debug", "info", "warn", "error", "critical", "off"}) {
    if (name == known) {
      spdlog::set_level(spdlog::level::from_str(name));
      return "";
    }
  }
  return "--log-level: expected trace, debug, info, warn, error, critical or off, got '" + name + "'";
}

}  // namespace evtol::program
