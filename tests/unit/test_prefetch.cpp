// Frames fetched a step ahead (vp/camera/prefetch.h) and depth images
// written on a thread of their own (vp/camera/ground_truth.h): the same
// frames and the same bytes as doing it inline, the source never called
// from two threads at once, and a failure reported for the frame or file it
// belongs to.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <thread>

#include "vp/camera/ground_truth.h"
#include "vp/camera/prefetch.h"
#include "vp/cpu/instruction_count.h"

namespace fs = std::filesystem;

namespace {

// Frame n at start s: a grey image whose pixels depend on both, and a
// source that fails at `fail_at`. It records every call and notices two at
// once.
class RecordingSource : public vp::ImageSource {
 public:
  explicit RecordingSource(uint64_t fail_at = ~0ull) : fail_at_(fail_at) {}
  vp::SourceFrame frame(uint64_t n, double start_s) override {
    if (busy_.exchange(true)) overlapped_ = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // long enough to overlap
    calls_.fetch_add(1);
    busy_ = false;
    if (n == fail_at_) throw std::runtime_error("frame " + std::to_string(n) + " is missing");
    vp::SourceFrame f;
    f.grey = cv::Mat(3, 5, CV_8UC1, cv::Scalar(static_cast<double>(n) * 7 + start_s * 1000));
    f.stamp = start_s;
    return f;
  }
  std::optional<uint64_t> count() const override { return std::nullopt; }
  int calls() const { return calls_; }
  bool overlapped() const { return overlapped_; }

 private:
  uint64_t fail_at_;
  std::atomic<bool> busy_{false}, overlapped_{false};
  std::atomic<int> calls_{0};
};

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(FramePrefetcher, APrefetchedFrameIsTheOneTheSourceGives) {
  RecordingSource source, reference;
  vp::FramePrefetcher prefetch(source);
  for (uint64_t n = 0; n < 5; ++n) {
    const double start = 0.001 * static_cast<double>(n);
    const vp::SourceFrame f = prefetch.frame(n, start);
    prefetch.ahead(n + 1, 0.001 * static_cast<double>(n + 1));
    EXPECT_TRUE(same(f.grey, reference.frame(n, start).grey)) << n;
    EXPECT_EQ(f.stamp, start);
  }
  prefetch.drop();
  EXPECT_EQ(prefetch.hits(), 4u);  // frames 1..4 came from the prefetch
  EXPECT_EQ(prefetch.misses(), 1u);
  EXPECT_EQ(source.calls(), 6);  // and frame 5 was fetched for nobody
  EXPECT_FALSE(source.overlapped());
}

TEST(FramePrefetcher, AnotherFrameOrTimeThanPrefetchedAsksTheSourceAgain) {
  RecordingSource source, reference;
  vp::FramePrefetcher prefetch(source);
  prefetch.ahead(1, 0.5);
  // The same frame at another time (a camera that started late) and another frame.
  EXPECT_TRUE(same(prefetch.frame(1, 0.25).grey, reference.frame(1, 0.25).grey));
  prefetch.ahead(2, 0.5);
  EXPECT_TRUE(same(prefetch.frame(3, 0.5).grey, reference.frame(3, 0.5).grey));
  EXPECT_EQ(prefetch.hits(), 0u);
  EXPECT_EQ(prefetch.misses(), 2u);
  EXPECT_EQ(source.calls(), 4);
  EXPECT_FALSE(source.overlapped());  // each miss waited for the prefetch it dropped
}

TEST(FramePrefetcher, AFailingFrameFailsWhenItIsAskedForOnly) {
  RecordingSource source(/*fail_at=*/2);
  vp::FramePrefetcher prefetch(source);
  prefetch.frame(1, 0.0);
  prefetch.ahead(2, 0.1);
  prefetch.drop();  // nobody asked for frame 2: not an error
  prefetch.ahead(2, 0.1);
  try {
    prefetch.frame(2, 0.1);
    FAIL() << "frame 2 should have failed";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "frame 2 is missing");
  }
}

TEST(GroundTruthRecorder, DepthImagesAreTheBytesImwriteGivesInline) {
  const fs::path dir = fs::temp_directory_path() / "slamvp-truth-depth";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<cv::Mat> depths;
  {
    vp::GroundTruthRecorder truth(dir);
    for (uint64_t n = 0; n < 12; ++n) {  // more than the writer's queue holds
      vp::SourceFrame f;
      f.depth = cv::Mat(48, 64, CV_16UC1);
      for (int y = 0; y < f.depth.rows; ++y)
        for (int x = 0; x < f.depth.cols; ++x)
          f.depth.at<uint16_t>(y, x) = static_cast<uint16_t>(1000 * n + 17 * x + 31 * y);
      f.stamp = 0.1 * static_cast<double>(n);
      depths.push_back(f.depth);
      truth.record(n, f);
    }
    truth.finish(std::nullopt);
  }
  for (uint64_t n = 0; n < depths.size(); ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(n));
    std::vector<uint8_t> inline_png;
    ASSERT_TRUE(cv::imencode(".png", depths[n], inline_png));
    EXPECT_EQ(bytes_of(dir / "depth" / name), std::string(inline_png.begin(), inline_png.end()))
        << name;
  }
}

TEST(GroundTruthRecorder, ADepthImageThatCannotBeWrittenIsNamedByFinish) {
  const fs::path dir = fs::temp_directory_path() / "slamvp-truth-unwritable";
  fs::remove_all(dir);
  fs::create_directories(dir / "depth" / "000001.png");  // a directory where the file goes
  vp::GroundTruthRecorder truth(dir);
  for (uint64_t n = 0; n < 3; ++n) {
    vp::SourceFrame f;
    f.depth = cv::Mat(4, 4, CV_16UC1, cv::Scalar(5000));
    try {
      truth.record(n, f);
    } catch (const std::runtime_error& e) {  // a later record may see it first
      EXPECT_NE(std::string(e.what()).find("000001.png: cannot write"), std::string::npos);
      return;
    }
  }
  try {
    truth.finish(std::nullopt);
    FAIL() << "finish should name the depth image it could not write";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("depth/000001.png: cannot write"), std::string::npos)
        << e.what();
  }
}

TEST(BlockStates, TheStateIsReadOncePerBlockAndThumbBlocksAreCountedFromTheirBytes) {
  // Thumb: a 16-bit instruction, a 32-bit one (0xF000 0xF800: BL), a 16-bit one.
  const uint8_t thumb[] = {0x00, 0xBF, 0x00, 0xF0, 0x00, 0xF8, 0x70, 0x47};
  const uint8_t arm[16] = {};
  vp::BlockStates states;
  int reads = 0;
  auto in_thumb = [&reads] {
    ++reads;
    return true;
  };
  auto in_arm = [&reads] {
    ++reads;
    return false;
  };
  bool t = false;
  EXPECT_EQ(states.count(thumb, 0x1000, sizeof thumb, in_thumb, &t), 3u);
  EXPECT_TRUE(t);
  EXPECT_EQ(states.count(thumb, 0x1000, sizeof thumb, in_arm, &t), 3u);  // remembered
  EXPECT_TRUE(t);
  EXPECT_EQ(reads, 1);
  EXPECT_EQ(states.count(arm, 0x2000, sizeof arm, in_arm, &t), 4u);
  EXPECT_FALSE(t);
  EXPECT_EQ(states.count(arm, 0x2000, 8, in_arm, &t), 2u);  // another block at that address
  EXPECT_EQ(reads, 3);
  // 0x1000 + 4096 halfwords maps to the same entry: it replaces the first.
  EXPECT_EQ(states.count(arm, 0x1000 + 2 * 4096, 8, in_arm), 2u);
  EXPECT_EQ(states.count(thumb, 0x1000, sizeof thumb, in_thumb), 3u);
  EXPECT_EQ(reads, 5);
}
