// The shared sample data (../shared/data next to the checkout) and what a
// test that needs it does without it: skips with a message, or fails when
// SLAMVP_REQUIRE_DATA=1 (as .ci/run runs the suite, so that CI never passes
// with tests that did not run).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace test {

inline std::filesystem::path shared_images() {
  return std::filesystem::path(SLAMVP_SOURCE_DIR) / ".." / "shared" / "data" / "images";
}

inline bool shared_data_required() {
  const char* v = std::getenv("SLAMVP_REQUIRE_DATA");
  return v && std::strcmp(v, "1") == 0;
}

}  // namespace test

// In a test body: skip (or fail, with SLAMVP_REQUIRE_DATA=1) when `dir` is absent.
#define SLAMVP_NEEDS_DIRECTORY(dir)                                                                \
  do {                                                                                             \
    if (!std::filesystem::is_directory(dir)) {                                                     \
      if (test::shared_data_required()) FAIL() << (dir) << " is absent and SLAMVP_REQUIRE_DATA=1"; \
      GTEST_SKIP() << (dir) << " is absent: skipped";                                              \
    }                                                                                              \
  } while (0)
