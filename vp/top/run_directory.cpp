#include "run_directory.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace vp {

namespace fs = std::filesystem;

namespace {
fs::path with_suffix(const fs::path& p, const char* suffix) {
  return fs::path(p.string() + suffix);
}
}  // namespace

RunDirectory::RunDirectory(const std::string& requested, const std::string& scenario_name) {
  if (!requested.empty()) {
    final_ = fs::path(requested);
    if (fs::exists(final_))
      throw std::runtime_error(final_.string() + ": output directory already exists");
    if (final_.has_parent_path()) fs::create_directories(final_.parent_path());
    work_ = with_suffix(final_, ".partial");
    fs::remove_all(work_);  // left over from an interrupted run into the same place
    fs::create_directory(work_);
    return;
  }
  const fs::path runs = "runs";
  fs::create_directories(runs);
  // Next counter after every existing run of this scenario, failed ones included:
  // names "<scenario>-<digits>" optionally followed by ".partial" or ".failed".
  unsigned long next = 1;
  const std::string prefix = scenario_name + "-";
  for (const auto& entry : fs::directory_iterator(runs)) {
    std::string n = entry.path().filename().string();
    if (n.compare(0, prefix.size(), prefix) != 0) continue;
    n.erase(0, prefix.size());
    for (const char* suffix : {".partial", ".failed"}) {
      const std::string sfx(suffix);
      if (n.size() > sfx.size() && n.compare(n.size() - sfx.size(), sfx.size(), sfx) == 0)
        n.resize(n.size() - sfx.size());
    }
    if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos)
      continue;
    next = std::max(next, std::stoul(n) + 1);
  }
  for (;; ++next) {
    char name[32];
    std::snprintf(name, sizeof name, "-%03lu", next);
    final_ = runs / (scenario_name + name);
    work_ = with_suffix(final_, ".partial");
    // create_directory is atomic: two concurrent runs never share a directory.
    if (!fs::exists(final_) && !fs::exists(with_suffix(final_, ".failed")) &&
        fs::create_directory(work_))
      return;
  }
}

void RunDirectory::commit() {
  fs::rename(work_, final_);
}

fs::path RunDirectory::fail(const std::string& why) {
  std::ofstream(work_ / "error.txt") << why << "\n";
  const fs::path failed = with_suffix(final_, ".failed");
  fs::remove_all(failed);
  fs::rename(work_, failed);
  return failed;
}

}  // namespace vp
