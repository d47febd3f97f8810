// A scenario of scenarios/ run as a user runs it (slamvp run SCENARIO --out
// DIR -q, with --set overrides), for the end-to-end tests. SLAMVP_BINARY and
// SLAMVP_SOURCE_DIR come from the test binary's build.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/process.h"

namespace test {

struct RunResult {
  std::string dir;  // the run directory
  ProcessResult result;
};

inline std::string scenario_file(const std::string& name) {
  return std::string(SLAMVP_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// Runs `scenario` (a path) into a fresh directory named `name`.
inline RunResult run_scenario(const std::string& scenario, const std::string& name,
                              const std::vector<std::string>& sets = {}) {
  const std::string dir = fresh_directory(name);
  std::vector<std::string> argv{SLAMVP_BINARY, "run", scenario, "--out", dir + "/run", "-q"};
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return {dir + "/run", run_process(argv)};
}

inline nlohmann::json json_file(const std::string& path) {
  return nlohmann::json::parse(read_file(path));
}

}  // namespace test
