// Runs a program as a user would and captures what it says.
#pragma once

#include <string>
#include <vector>

namespace test {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal number if killed by a signal
  std::string out;
  std::string err;
};

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& cwd = {});

// A fresh, empty directory for one test (removed first if it exists).
std::string fresh_directory(const std::string& name);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace test
