// A gzip file's text, for the tests of run.trace.format: json.gz ("" when it
// cannot be opened).
#pragma once

#include <zlib.h>

#include <string>

namespace test {

inline std::string gunzip_file(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return {};
  std::string out;
  char buf[1 << 16];
  for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) out.append(buf, static_cast<size_t>(n));
  gzclose(f);
  return out;
}

}  // namespace test
