// Writing a run's output files.
#pragma once

#include <filesystem>
#include <string>

namespace vp {

// Writes `text` to `path`, throwing std::runtime_error naming the file on failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace vp
