// Camera frame timing against values worked out by hand from the pixel
// clock: edge n at round(n * 10^12 / 25175000) ps.
#include <gtest/gtest.h>

#include "vp/camera/camera.h"

using vp::ps_time;

namespace {
// A known image per frame: pixel (x, y) of frame n is (x + 3y + 7n) mod 256.
class PatternSource : public vp::ImageSource {
 public:
  PatternSource(int width, int height, std::optional<uint64_t> frames = std::nullopt)
      : width_(width), height_(height), frames_(frames) {}
  vp::SourceFrame frame(uint64_t n, double start_s) override {
    vp::SourceFrame f;
    f.grey.create(height_, width_, CV_8UC1);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        f.grey.at<uint8_t>(y, x) = static_cast<uint8_t>(x + 3 * y + 7 * static_cast<int>(n));
    f.stamp = start_s;
    return f;
  }
  std::optional<uint64_t> count() const override { return frames_; }

 private:
  int width_, height_;
  std::optional<uint64_t> frames_;
};

struct CameraBench {
  vp::Tracer tracer;
  vp::StatsRegistry stats;
  vp::FrameTable frames{tracer};
  vp::GroundTruthRecorder truth{{}};
  vp::Camera camera;
  explicit CameraBench(const vp::CameraConfig& c = {},
                       std::optional<uint64_t> source_frames = std::nullopt)
      : camera("camera", c,
               std::make_unique<PatternSource>(static_cast<int>(c.width),
                                               static_cast<int>(c.height), source_frames),
               truth, frames, stats, tracer) {}
};
}  // namespace

TEST(VideoTiming, VgaFrameGeometry) {
  const vp::VideoTiming t = vp::VideoTiming::from(vp::CameraConfig{});
  EXPECT_EQ(t.frame_clocks, 800u * 525u);
  EXPECT_EQ(t.pixel_edge(0, 1, 0), 800u);
  EXPECT_EQ(t.readout_end_edge(0), 479u * 800u + 640u);  // 383840
  EXPECT_EQ(t.pixel_edge(2, 0, 5), 2u * 420000u + 5u);
}

TEST(VideoTiming, SetFrameRateStretchesBlankingToWholeClocks) {
  vp::CameraConfig c;
  c.fps = 30;
  EXPECT_EQ(vp::VideoTiming::from(c).frame_clocks, 839167u);  // round(25175000 / 30)
}

TEST(Camera, FramesStartAndEndOnPixelClockEdges) {
  CameraBench b;
  // Three frames start by 40 ms (0, 16.68, 33.37 ms); two are read out.
  sc_core::sc_start(sc_core::sc_time(40, sc_core::SC_MS));
  EXPECT_EQ(b.camera.frames_read_out(), 2u);
  EXPECT_EQ(b.camera.pixel_time(0, 1, 0), ps_time(31'777'557));      // edge 800
  EXPECT_EQ(b.camera.pixel_time(1, 0, 0), ps_time(16'683'217'478));  // edge 420000
  EXPECT_EQ(b.frames.done_count(), 2u);
  EXPECT_EQ(b.frames.csv(),
            "frame,t_start_ns,t_end_ns,t_done_ns,latency_ns\n"
            "0,0.000,15246871.897,15246871.897,15246871.897\n"         // edge 383840
            "1,16683217.478,31930089.374,31930089.374,15246871.896\n"  // edges 420000, 803840
            "2,33366434.955,,,\n");
}

TEST(Camera, SetFrameRateAndStartOffsetMoveEveryFrame) {
  vp::CameraConfig c;
  c.fps = 30;
  c.start = vp::Duration::from_ms(1);
  CameraBench b(c);
  sc_core::sc_start(sc_core::sc_time(60, sc_core::SC_MS));
  EXPECT_EQ(b.camera.pixel_time(0, 0, 0), ps_time(1'000'000'000));
  // Frame 1 at edge 839167 after the start: round(839167e12 / 25175000) ps.
  EXPECT_EQ(b.camera.pixel_time(1, 0, 0), ps_time(1'000'000'000 + 33'333'346'574ull));
  // Frame 1 is read out 383840 clocks after its start, at 49.58 ms.
  EXPECT_EQ(b.frames.done_count(), 2u);
}

TEST(FrameTable, SummaryCountsDoneFramesAndTheirLatency) {
  vp::Tracer tracer;
  vp::FrameTable t(tracer);
  const int end = t.add_time_column("t_end_ns", true);
  const int extra = t.add_time_column("t_extra_ns", false);
  std::vector<uint64_t> done;
  t.on_done = [&](uint64_t f, const sc_core::sc_time&) { done.push_back(f); };
  t.start(0, ps_time(0));
  t.set_time(0, end, ps_time(4'000'000'000));  // 4 ms
  t.start(1, ps_time(10'000'000'000));
  t.set_time(1, extra, ps_time(11'000'000'000));
  EXPECT_EQ(done, std::vector<uint64_t>{0});    // frame 1 still misses its required column
  t.set_time(1, end, ps_time(16'000'000'000));  // 6 ms latency
  EXPECT_EQ(done, (std::vector<uint64_t>{0, 1}));
  const nlohmann::json s = t.summary();
  EXPECT_EQ(s["count"], 2);
  EXPECT_DOUBLE_EQ(s["fps"].get<double>(), 1.0 / 0.012);  // done at 4 ms and 16 ms
  EXPECT_DOUBLE_EQ(s["latency_ms"]["max"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(s["latency_ms"]["p50"].get<double>(), 4.0);
}
