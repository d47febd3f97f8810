// Where a run's outputs go. Files are written into "<dir>.partial" and the
// directory is renamed to <dir> only when the run has succeeded; a failed or
// interrupted run becomes "<dir>.failed" with error.txt saying why. So a
// directory named like a complete run always holds a complete run.
#pragma once

#include <filesystem>
#include <string>

#include "vp/kernel/files.h"

namespace vp {

class RunDirectory {
 public:
  // `requested` empty: runs/<scenario>-NNN with the next free counter.
  // Throws std::runtime_error if `requested` already exists.
  RunDirectory(const std::string& requested, const std::string& scenario_name);

  const std::filesystem::path& final_path() const { return final_; }
  std::filesystem::path file(const std::string& name) const { return work_ / name; }

  void commit();                                       // -> <dir>
  std::filesystem::path fail(const std::string& why);  // -> <dir>.failed, returns it

 private:
  std::filesystem::path final_;
  std::filesystem::path work_;
};

}  // namespace vp
