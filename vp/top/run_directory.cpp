#include "run_directory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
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

fs::path normalised_out_path(const std::string& requested) {
  if (requested.empty()) throw std::runtime_error("--out: an empty path names no directory");
  fs::path p = fs::path(requested).lexically_normal();
  while (p.has_relative_path() && p.filename().empty()) p = p.parent_path();  // "out/" -> "out"
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw std::runtime_error("--out " + requested + ": names no new directory");
  return p;
}

RunDirectory::RunDirectory(const std::string& requested, const std::string& scenario_name) {
  if (!requested.empty()) {
    final_ = normalised_out_path(requested);
    if (final_.has_parent_path()) fs::create_directories(final_.parent_path());
    // The lock first: a second run into the same place stops here.
    lock_path_ = with_suffix(final_, ".lock");
    for (;;) {
      lock_fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (lock_fd_ < 0)
        throw std::runtime_error(lock_path_.string() + ": cannot create: " + std::strerror(errno));
      if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(lock_fd_);
        lock_fd_ = -1;  // another run's lock file: not ours to remove
        throw std::runtime_error(final_.string() +
                                 ": another run is writing this output directory (" +
                                 lock_path_.string() + " is locked)");
      }
      // Locked; but if the holder we waited on unlinked the file meanwhile,
      // the lock is on a file nobody else will see: take the new one.
      struct stat held {
      }, named{};
      if (::fstat(lock_fd_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 &&
          held.st_ino == named.st_ino && held.st_dev == named.st_dev)
        break;
      ::close(lock_fd_);
      lock_fd_ = -1;
    }
    if (fs::exists(final_)) {
      release();
      throw std::runtime_error(final_.string() + ": output directory already exists");
    }
    work_ = with_suffix(final_, ".partial");
    if (fs::exists(work_)) {
      std::fprintf(stderr, "slamvp: removing %s, left by an interrupted run\n", work_.c_str());
      fs::remove_all(work_);
    }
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
  release();
}

fs::path RunDirectory::fail(const std::string& why) {
  std::ofstream(work_ / "error.txt") << why << "\n";
  const fs::path failed = with_suffix(final_, ".failed");
  if (fs::exists(failed)) {
    std::fprintf(stderr, "slamvp: replacing %s of an earlier run\n", failed.c_str());
    fs::remove_all(failed);
  }
  fs::rename(work_, failed);
  release();
  return failed;
}

RunDirectory::~RunDirectory() {
  release();
}

void RunDirectory::release() {
  if (lock_fd_ < 0) return;
  // Unlinked while still held, so no run can lock a file that is going away
  // and still find this run's directory half made.
  std::error_code ec;
  fs::remove(lock_path_, ec);
  ::close(lock_fd_);
  lock_fd_ = -1;
}

}  // namespace vp
