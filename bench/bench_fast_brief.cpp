// The FAST + BRIEF IP against OpenCV on one synthetic VGA frame (t = 20,
// NMS): cv::FAST alone; the core's detection, alone and with a BRIEF-128
// descriptor per corner; the stream datapath the model runs; and the whole
// SystemC model per frame (line beats in at their pixel times, records out
// through its FIFO to a consumer that takes them at once). Goal: the model
// at most 2x cv::FAST plus the core's descriptors (BM_CoreFastBrief minus
// BM_CoreFast).
#include <benchmark/benchmark.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <opencv2/features2d.hpp>
#include <systemc>

#include "ip/fast_brief/core.h"
#include "ip/fast_brief/model.h"
#include "ip/fast_brief/stream_extractor.h"
#include "synthetic_frame.h"
#include "tests/support/services.h"

namespace {

const cv::Mat& frame() {
  return bench::synthetic_vga_frame();
}

using bench::view;

void BM_OpenCvFast(benchmark::State& state) {
  std::vector<cv::KeyPoint> kp;
  for (auto _ : state) {
    cv::FAST(frame(), kp, 20, true, cv::FastFeatureDetector::TYPE_9_16);
    benchmark::DoNotOptimize(kp.data());
  }
  state.counters["corners"] = static_cast<double>(kp.size());
}
BENCHMARK(BM_OpenCvFast)->Unit(benchmark::kMillisecond);

void BM_CoreFast(benchmark::State& state) {
  std::vector<fast_brief::Corner> corners;
  for (auto _ : state) {
    corners = fast_brief::detect(view(frame()), 20, true);
    benchmark::DoNotOptimize(corners.data());
  }
  state.counters["corners"] = static_cast<double>(corners.size());
}
BENCHMARK(BM_CoreFast)->Unit(benchmark::kMillisecond);

void BM_CoreBrief(benchmark::State& state) {
  // The descriptors alone, for the corners cv::FAST finds.
  std::vector<cv::KeyPoint> kp;
  cv::FAST(frame(), kp, 20, true, cv::FastFeatureDetector::TYPE_9_16);
  std::vector<fast_brief::Descriptor> descriptors(kp.size());
  for (auto _ : state) {
    for (size_t i = 0; i < kp.size(); ++i)
      descriptors[i] = fast_brief::brief(view(frame()), static_cast<int>(kp[i].pt.x),
                                         static_cast<int>(kp[i].pt.y));
    benchmark::DoNotOptimize(descriptors.data());
  }
  state.counters["descriptors"] = static_cast<double>(kp.size());
}
BENCHMARK(BM_CoreBrief)->Unit(benchmark::kMicrosecond);

void BM_CoreFastBrief(benchmark::State& state) {
  std::vector<fast_brief::Descriptor> descriptors;
  for (auto _ : state) {
    const auto corners = fast_brief::detect(view(frame()), 20, true);
    descriptors.clear();
    // BRIEF needs the 9 x 9 patch: corners 4 pixels from the border.
    for (const auto& c : corners)
      if (c.x >= 4 && c.y >= 4 && c.x < frame().cols - 4 && c.y < frame().rows - 4)
        descriptors.push_back(fast_brief::brief(view(frame()), c.x, c.y));
    benchmark::DoNotOptimize(descriptors.data());
  }
  state.counters["descriptors"] = static_cast<double>(descriptors.size());
}
BENCHMARK(BM_CoreFastBrief)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// The IP model's datapath (ip/fast_brief/stream_extractor.h): the frame pushed
// line by line, as the camera's line-mode beats bring it; FAST, NMS and a
// descriptor for every feature.
void BM_StreamExtractor(benchmark::State& state) {
  fast_brief::StreamExtractor ex(frame().cols, frame().rows);
  std::vector<fast_brief::Feature> features;
  for (auto _ : state) {
    features.clear();
    ex.start_frame(20, true);
    for (int y = 0; y < frame().rows; ++y)
      ex.push(y, 0, frame().ptr<uint8_t>(y), frame().cols, features);
    benchmark::DoNotOptimize(features.data());
  }
  state.counters["features"] = static_cast<double>(features.size());
}
BENCHMARK(BM_StreamExtractor)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// The IP model fed a VGA frame's line beats (each carrying its pixels' times)
// at the frame's start, as the camera's line mode would over the frame: the
// beats' times, not the call's, set every record's time, so the result is the
// same and the camera's own cost (bench_camera) is left out. Its output FIFO
// is drained at once (no bus): only the model's own cost is timed.
struct IpHarness : sc_core::sc_module {
  test::ServiceSet shared;
  vp::Tracer& tracer = shared.tracer;
  vp::StatsRegistry& stats = shared.stats;
  vp::FrameTable& frames = shared.frames;
  vp::CameraConfig camera;
  vp::ClockDomain pixel_clock{"pclk", camera.pclk_hz};
  vp::FastBriefIp ip{"ip", shared.services, config(), camera};
  tlm_utils::simple_initiator_socket<IpHarness> regs{"regs"};
  uint64_t records = 0;

  static vp::FastBriefConfig config() {
    vp::FastBriefConfig c;
    c.enabled = true;
    return c;
  }
  explicit IpHarness(sc_core::sc_module_name n) : sc_module(n) {
    regs.bind(ip.socket);
    SC_HAS_PROCESS(IpHarness);
    SC_THREAD(feed);
    SC_THREAD(drain);
  }
  void feed() {
    uint32_t control = FAST_BRIEF_CONTROL_ENABLE | FAST_BRIEF_CONTROL_NMS;
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_address(FAST_BRIEF_CONTROL);
    gp.set_data_ptr(reinterpret_cast<unsigned char*>(&control));
    gp.set_data_length(4);
    sc_core::sc_time delay;
    regs->b_transport(gp, delay);
    const uint64_t frame_clocks = camera.h_total * camera.v_total;
    for (uint64_t n = 0;; ++n) {
      for (uint32_t y = 0; y < 480; ++y) {
        vp::VideoBeat b;
        b.frame = n;
        b.line = y;
        b.count = 640;
        b.pixels = frame().ptr<uint8_t>(static_cast<int>(y));
        b.start_of_frame = y == 0;
        b.end_of_line = true;
        b.pixel_clock = &pixel_clock;
        b.first_edge = n * frame_clocks + y * camera.h_total;
        ip.on_video(b);
      }
      wait(pixel_clock.edge((n + 1) * frame_clocks) - sc_core::sc_time_stamp());
    }
  }
  void drain() {
    std::vector<uint8_t> bytes(4096);
    while (true) {
      while (ip.output.empty()) wait(ip.output.data_ready);
      bool last = false;
      while (!ip.output.empty()) ip.output.pop(bytes.data(), bytes.size(), &last);
      ip.output.on_delivered(ip.output.popped_total(), sc_core::sc_time_stamp());
    }
  }
};

void BM_IpModelPerFrame(benchmark::State& state) {
  static IpHarness harness("harness");
  const sc_core::sc_time period =
      harness.pixel_clock.cycles(harness.camera.h_total * harness.camera.v_total);
  auto features = [] { return harness.stats.to_json()["fast_brief"]["features"].get<uint64_t>(); };
  const uint64_t before = features();
  uint64_t frames = 0;
  for (auto _ : state) {
    sc_core::sc_start(period);
    ++frames;
  }
  state.counters["features"] =
      static_cast<double>(features() - before) / static_cast<double>(std::max<uint64_t>(frames, 1));
}
BENCHMARK(BM_IpModelPerFrame)->Unit(benchmark::kMillisecond);

}  // namespace
