#include "image_codecs.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "image_codecs_abi.h"

namespace vp {
namespace {

namespace fs = std::filesystem;

constexpr const char* kModule = "libslamvp_image_codecs.so";

// Beside the executable (the build tree's slamvp), LIBDIR/slamvp next to its
// BINDIR (installed), else where this build put it (test and benchmark
// executables live in subdirectories of the build tree).
std::vector<fs::path> candidates() {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back(exe.parent_path() / kModule);
    out.push_back(exe.parent_path().parent_path() / SLAMVP_INSTALL_LIBDIR / "slamvp" / kModule);
  }
  out.emplace_back(SLAMVP_IMAGE_CODECS_BUILD_PATH);
  return out;
}

const ImageCodecsTable& load() {
  std::string reasons;
  for (const fs::path& path : candidates()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      reasons += "; " + path.string() + ": " + (why ? why : "cannot be loaded");
      continue;
    }
    auto entry =
        reinterpret_cast<SlamvpImageCodecsEntry>(::dlsym(handle, SLAMVP_IMAGE_CODECS_ENTRY));
    const ImageCodecsTable* table = entry ? entry() : nullptr;
    if (!table || table->version != kImageCodecsVersion) {
      reasons += "; " + path.string() + ": not this build's image-codecs module";
      continue;
    }
    return *table;  // loaded for the rest of the process
  }
  if (reasons.empty())
    reasons = "; found in none of " + [] {
      std::string list;
      for (const fs::path& p : candidates()) list += (list.empty() ? "" : ", ") + p.string();
      return list;
    }();
  throw std::runtime_error(std::string("cannot load the image codecs (") + kModule + ")" + reasons);
}

const ImageCodecsTable& codecs() {
  static const ImageCodecsTable& table = load();  // once, thread-safe; retried after a throw
  return table;
}

}  // namespace

void load_image_codecs() {
  codecs();
}

cv::Mat read_image(const std::string& path, int flags) {
  return codecs().read(path, flags);
}

}  // namespace vp
