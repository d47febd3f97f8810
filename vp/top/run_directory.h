// Where a run's outputs go. Files are written into "<dir>.partial" and the
// directory is renamed to <dir> only when the run has succeeded; a failed or
// interrupted run becomes "<dir>.failed" with error.txt saying why. So a
// directory named like a complete run always holds a complete run.
//
// A run owns its directory: with --out DIR it holds an exclusive lock on
// "<dir>.lock" (flock) from before it looks at DIR until DIR or DIR.failed
// is in place, so a second run into the same DIR refuses before touching
// anything. Anything of an earlier run it removes (a DIR.partial left by a
// killed run, a DIR.failed it replaces) it names on stderr.
#pragma once

#include <filesystem>
#include <string>

#include "vp/kernel/files.h"

namespace vp {

class RunDirectory {
 public:
  // `requested` empty: runs/<scenario>-NNN with the next free counter.
  // Throws std::runtime_error (bad input: nothing was touched) if
  // `requested` already exists or another run holds it.
  RunDirectory(const std::string& requested, const std::string& scenario_name);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::filesystem::path& final_path() const { return final_; }
  std::filesystem::path file(const std::string& name) const { return work_ / name; }

  void commit();                                       // -> <dir>
  std::filesystem::path fail(const std::string& why);  // -> <dir>.failed, returns it

 private:
  void release();

  std::filesystem::path final_;
  std::filesystem::path work_;
  std::filesystem::path lock_path_;
  int lock_fd_ = -1;
};

// The directory `--out` names, without trailing separators ("out/" is "out").
// Throws std::runtime_error for an empty path or one that names no directory
// ("/", ".", "..").
std::filesystem::path normalised_out_path(const std::string& requested);

}  // namespace vp
