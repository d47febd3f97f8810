// Camera frame timing against values worked out by hand from the pixel
// clock: edge n at round(n * 10^12 / 25175000) ps.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "tests/support/image_sources.h"
#include "vp/camera/camera.h"

using vp::ps_time;

namespace {
using PatternSource = test::RampSource;  // pixel (x, y) of frame n: (x + 3y + 7n) mod 256

struct CameraBench : test::CameraRig {
  explicit CameraBench(const vp::CameraConfig& c = {},
                       std::optional<uint64_t> source_frames = std::nullopt)
      : CameraRig("camera", c,
                  std::make_unique<PatternSource>(static_cast<int>(c.width),
                                                  static_cast<int>(c.height), source_frames)) {}
};
}  // namespace

TEST(VideoTiming, VgaFrameGeometry) {
  // A geometry of the test's own (not the defaults): 100 x 60 active in 130 x 71.
  vp::CameraConfig c;
  c.width = 100;
  c.height = 60;
  c.h_total = 130;
  c.v_total = 71;
  const vp::VideoTiming t = vp::VideoTiming::from(c);
  EXPECT_EQ(t.frame_clocks, 9230u);  // 130 x 71
  EXPECT_EQ(t.pixel_edge(0, 1, 0), 130u);
  EXPECT_EQ(t.readout_end_edge(0), 59u * 130u + 100u);  // the clock after the last pixel
  EXPECT_EQ(t.pixel_edge(2, 3, 5), 2u * 9230u + 3u * 130u + 5u);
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

TEST(Camera, EveryFrameTheFirstTooComesFromThePrefetch) {
  // Frame 0 is fetched while the platform is built, frame n + 1 while frame n streams.
  CameraBench b;
  sc_core::sc_start(sc_core::sc_time(40, sc_core::SC_MS));  // frames 0, 1 and 2 start
  EXPECT_EQ(b.camera.prefetch_hits(), 3u);
  EXPECT_EQ(b.camera.prefetch_misses(), 0u);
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

namespace {
// Records every pixel the stream delivers: value and time, by (frame, y, x).
struct PixelRecorder : vp::VideoSink {
  struct Pixel {
    uint8_t value;
    sc_core::sc_time time;
    bool operator==(const Pixel& o) const { return value == o.value && time == o.time; }
  };
  std::map<std::tuple<uint64_t, uint32_t, uint32_t>, Pixel> pixels;
  size_t beats = 0, starts_of_frame = 0, ends_of_line = 0;
  void on_video(const vp::VideoBeat& b) override {
    ++beats;
    starts_of_frame += b.start_of_frame;
    ends_of_line += b.end_of_line;
    // Delivered at the first pixel's time.
    EXPECT_EQ(sc_core::sc_time_stamp(), b.pixel_time(0));
    for (uint32_t i = 0; i < b.count; ++i)
      pixels[{b.frame, b.line, b.first_pixel + i}] = Pixel{b.pixels[i], b.pixel_time(i)};
  }
};
}  // namespace

TEST(Camera, LineAndPixelModesDeliverIdenticalPixelsAtIdenticalTimes) {
  vp::CameraConfig line_mode;
  line_mode.width = 64;
  line_mode.height = 48;
  line_mode.h_total = 80;
  line_mode.v_total = 53;
  vp::CameraConfig pixel_mode = line_mode;
  pixel_mode.mode = "pixel";
  vp::Tracer tracer;
  vp::StatsRegistry stats_a, stats_b;
  vp::FrameTable frames_a(tracer), frames_b(tracer);
  vp::GroundTruthRecorder truth({});
  vp::Camera a("line_camera", line_mode, std::make_unique<PatternSource>(64, 48), truth, frames_a,
               stats_a, tracer);
  vp::Camera b("pixel_camera", pixel_mode, std::make_unique<PatternSource>(64, 48), truth, frames_b,
               stats_b, tracer);
  PixelRecorder by_line, by_pixel;
  a.subscribe(by_line);
  b.subscribe(by_pixel);
  // Two whole frames: frame 2 starts at 2 x 80 x 53 clocks, 336.8 us at 25.175 MHz.
  sc_core::sc_start(sc_core::sc_time(336, sc_core::SC_US));
  ASSERT_EQ(by_line.pixels.size(), 2u * 64u * 48u);
  EXPECT_TRUE(by_line.pixels == by_pixel.pixels);
  EXPECT_EQ(by_line.beats, 2u * 48u);
  EXPECT_EQ(by_pixel.beats, 2u * 64u * 48u);
  EXPECT_EQ(by_line.starts_of_frame, 2u);
  EXPECT_EQ(by_pixel.starts_of_frame, 2u);
  EXPECT_EQ(by_line.ends_of_line, 2u * 48u);
  EXPECT_EQ(by_pixel.ends_of_line, 2u * 48u);
  // Pixel (5, 7) of frame 1: edge 1 x 4240 + 7 x 80 + 5 = 4805, value 5 + 21 + 7.
  const auto& p = by_line.pixels.at({1, 7, 5});
  EXPECT_EQ(p.value, 33);
  EXPECT_EQ(p.time, ps_time(190'863'952));  // round(4805e12 / 25175000)
}

TEST(Camera, AFiniteSourceEndsAfterItsLastFrame) {
  vp::CameraConfig c;
  CameraBench b(c, 2);
  sc_core::sc_start(sc_core::sc_time(60, sc_core::SC_MS));
  EXPECT_EQ(b.camera.frames_read_out(), 2u);
  EXPECT_TRUE(b.camera.source_exhausted());
  EXPECT_EQ(b.frames.done_count(), 2u);
}
