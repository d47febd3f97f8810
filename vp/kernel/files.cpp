#include "files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace vp {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write: " + std::strerror(errno));
}

}  // namespace vp
