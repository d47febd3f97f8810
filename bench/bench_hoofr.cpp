// The HOOFR cores and IP models on synthetic frames (room_box, circle): the
// extractor on one VGA frame and one 720p frame, and the matcher on two
// consecutive frames' keypoints (queries of the first against the second);
// then each SystemC model doing the same work (goal: each at most 2x its
// core).
#include <benchmark/benchmark.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <cstring>
#include <memory>
#include <systemc>

#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_extract/model.h"
#include "ip/hoofr_match/core.h"
#include "ip/hoofr_match/model.h"
#include "synthetic_frame.h"
#include "tests/support/services.h"
#include "vp/mem/fixed_latency_memory.h"

namespace {

cv::Mat render(int width, int height, double t) {
  cv::Mat grey, depth;
  vp::SyntheticScene("room_box", 1)
      .render(vp::Trajectory("circle", 0.5, 1).at(t),
              vp::PinholeIntrinsics::from_fov(width, height, 60), grey, depth);
  return grey;
}

void BM_HoofrExtractCore(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const cv::Mat grey = render(width, height, 0.5);
  std::vector<hoofr::Keypoint> keypoints;
  for (auto _ : state) {
    keypoints = hoofr::extract(bench::view(grey), {});
    benchmark::DoNotOptimize(keypoints.data());
  }
  state.counters["keypoints"] = static_cast<double>(keypoints.size());
}
BENCHMARK(BM_HoofrExtractCore)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond);

hoofr::MatchTable table_of(const cv::Mat& grey) {
  std::vector<uint32_t> start;
  const auto keypoints = hoofr::extract(bench::view(grey), {}, &start);
  hoofr::MatchTable t;
  for (const auto& k : keypoints) {
    t.descriptors.push_back(k.descriptor);
    t.cells.push_back(static_cast<uint16_t>(k.cell));
  }
  t.cell_start = start;
  return t;
}

void BM_HoofrMatchCore(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const hoofr::MatchTable previous = table_of(render(width, height, 0.5));
  const hoofr::MatchTable current = table_of(render(width, height, 0.5 + 1.0 / 30));
  std::vector<hoofr::MatchResult> results;
  for (auto _ : state) {
    results = hoofr::match(previous, current);
    benchmark::DoNotOptimize(results.data());
  }
  uint64_t comparisons = 0;
  for (const auto& r : results) comparisons += r.candidates;
  state.counters["queries"] = static_cast<double>(results.size());
  state.counters["comparisons"] = static_cast<double>(comparisons);
}
BENCHMARK(BM_HoofrMatchCore)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond);

// The extractor model fed a frame's line beats (each carrying its pixels'
// times) at the frame's start, as the camera's line mode would over the
// frame; its record buffer drained at once (no bus): the model's own cost.
struct ExtractHarness : sc_core::sc_module {
  test::ServiceSet shared;
  vp::CameraConfig camera;
  vp::ClockDomain pixel_clock;
  std::unique_ptr<vp::HoofrExtractIp> ip;
  tlm_utils::simple_initiator_socket<ExtractHarness> regs{"regs"};
  cv::Mat grey;

  ExtractHarness(sc_core::sc_module_name n, int width, int height)
      : sc_module(n), camera(camera_of(width, height)), pixel_clock("pclk", camera.pclk_hz) {
    vp::HoofrExtractConfig c;
    c.enabled = true;
    ip = std::make_unique<vp::HoofrExtractIp>("ip", shared.services, c, camera);
    regs.bind(ip->socket);
    grey = render(width, height, 0.5);
    SC_HAS_PROCESS(ExtractHarness);
    SC_THREAD(feed);
    SC_THREAD(drain);
  }
  static vp::CameraConfig camera_of(int width, int height) {
    vp::CameraConfig c;
    c.width = static_cast<uint64_t>(width);
    c.height = static_cast<uint64_t>(height);
    c.h_total = c.width + 160;
    c.v_total = c.height + 45;
    return c;
  }
  void feed() {
    uint32_t control = HOOFR_EXTRACT_CONTROL_ENABLE;
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_address(HOOFR_EXTRACT_CONTROL);
    gp.set_data_ptr(reinterpret_cast<unsigned char*>(&control));
    gp.set_data_length(4);
    sc_core::sc_time delay;
    regs->b_transport(gp, delay);
    const uint64_t frame_clocks = camera.h_total * camera.v_total;
    for (uint64_t n = 0;; ++n) {
      while (!active) wait(wake);
      const uint64_t first = pixel_clock.edge_at_or_after(sc_core::sc_time_stamp());
      for (uint32_t y = 0; y < camera.height; ++y) {
        vp::VideoBeat b;
        b.frame = n;
        b.line = y;
        b.count = static_cast<uint32_t>(camera.width);
        b.pixels = grey.ptr<uint8_t>(static_cast<int>(y));
        b.start_of_frame = y == 0;
        b.end_of_line = true;
        b.pixel_clock = &pixel_clock;
        b.first_edge = first + y * camera.h_total;
        ip->on_video(b);
      }
      wait(pixel_clock.edge(first + frame_clocks) - sc_core::sc_time_stamp());
    }
  }
  bool active = false;  // only the harness being timed feeds frames
  sc_core::sc_event wake;
  void drain() {
    std::vector<uint8_t> bytes(1 << 16);
    while (true) {
      while (ip->output.empty()) wait(ip->output.data_ready);
      bool last = false;
      while (!ip->output.empty()) ip->output.pop(bytes.data(), bytes.size(), &last);
      ip->output.on_delivered(ip->output.popped_total(), sc_core::sc_time_stamp());
    }
  }
  sc_core::sc_time period() const { return pixel_clock.cycles(camera.h_total * camera.v_total); }
};

// The matcher model with the two tables of consecutive frames in a
// fixed-latency memory: one command per iteration, run to its end.
struct MatchHarness : sc_core::sc_module {
  test::ServiceSet shared;
  std::unique_ptr<vp::HoofrMatchIp> ip;
  std::unique_ptr<vp::FixedLatencyMemory> memory;
  tlm_utils::simple_initiator_socket<MatchHarness> regs{"regs"};
  uint32_t queries = 0;
  uint64_t comparisons = 0;
  static constexpr uint64_t kIndex[2] = {0x1000, 0x2000}, kTable[2] = {0x10000, 0x100000};
  static constexpr uint64_t kResults = 0x200000;

  MatchHarness(sc_core::sc_module_name n, int width, int height) : sc_module(n) {
    vp::HoofrMatchConfig c;
    c.enabled = true;
    ip = std::make_unique<vp::HoofrMatchIp>("ip", shared.services, c, 8);
    vp::DdrConfig d;
    d.model = "fixed_latency";
    d.size = vp::ByteSize{4u << 20};
    memory = std::make_unique<vp::FixedLatencyMemory>("memory", d, shared.stats, "ddr",
                                                      shared.tracer, vp::Duration::from_us(100));
    ip->master.socket.bind(memory->socket);
    regs.bind(ip->socket);
    uint32_t counts[2];
    for (int t = 0; t < 2; ++t) {
      std::vector<uint32_t> start;
      const auto keypoints =
          hoofr::extract(bench::view(render(width, height, 0.5 + t / 30.0)), {}, &start);
      counts[t] = static_cast<uint32_t>(keypoints.size());
      for (size_t k = 0; k < keypoints.size(); ++k) {
        hoofr_record r{};
        r.x = static_cast<uint16_t>(keypoints[k].x);
        r.y = static_cast<uint16_t>(keypoints[k].y);
        r.cell = static_cast<uint16_t>(keypoints[k].cell);
        std::memcpy(r.u.keypoint.descriptor, keypoints[k].descriptor.data(), 32);
        memory->storage().write(kTable[t] + k * HOOFR_RECORD_BYTES, &r, HOOFR_RECORD_BYTES);
      }
      for (size_t i = 0; i < start.size(); ++i) {
        const auto v = static_cast<uint16_t>(start[i]);
        memory->storage().write(kIndex[t] + 2 * i, &v, 2);
      }
    }
    queries = counts[0];
    ip->on_command = [this](const vp::HoofrMatchIp::Command& cmd) {
      comparisons = cmd.comparisons;
    };
    write_after_start_ = {{HOOFR_MATCH_GRID, HOOFR_MATCH_GRID_VALUE(24, 14)},
                          {HOOFR_MATCH_QUERY_TABLE, static_cast<uint32_t>(kTable[0])},
                          {HOOFR_MATCH_QUERY_INDEX, static_cast<uint32_t>(kIndex[0])},
                          {HOOFR_MATCH_QUERY_COUNT, counts[0]},
                          {HOOFR_MATCH_CANDIDATE_TABLE, static_cast<uint32_t>(kTable[1])},
                          {HOOFR_MATCH_CANDIDATE_INDEX, static_cast<uint32_t>(kIndex[1])},
                          {HOOFR_MATCH_CANDIDATE_COUNT, counts[1]},
                          {HOOFR_MATCH_RESULTS, static_cast<uint32_t>(kResults)}};
  }
  void write(uint32_t offset, uint32_t value) {
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_address(offset);
    gp.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    gp.set_data_length(4);
    gp.set_streaming_width(4);
    sc_core::sc_time delay;
    regs->b_transport(gp, delay);
  }
  void command() {
    if (!programmed_) {
      for (const auto& [offset, value] : write_after_start_) write(offset, value);
      programmed_ = true;
    }
    write(HOOFR_MATCH_CONTROL, HOOFR_MATCH_CONTROL_START);
    sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));  // a command takes well under 1 ms
  }

 private:
  std::vector<std::pair<uint32_t, uint32_t>> write_after_start_;
  bool programmed_ = false;
};

// Every harness is built before the simulation first runs (SystemC forbids
// new modules after that).
struct Harnesses {
  ExtractHarness extract_vga{"extract_vga", 640, 480}, extract_720p{"extract_720p", 1280, 720};
  MatchHarness match_vga{"match_vga", 640, 480}, match_720p{"match_720p", 1280, 720};
  static Harnesses& get() {
    static Harnesses h;
    return h;
  }
};

void BM_HoofrExtractModelPerFrame(benchmark::State& state) {
  ExtractHarness& h =
      state.range(0) == 640 ? Harnesses::get().extract_vga : Harnesses::get().extract_720p;
  ExtractHarness& other =
      state.range(0) == 640 ? Harnesses::get().extract_720p : Harnesses::get().extract_vga;
  // One frame of this harness per iteration; the other one waits, so that
  // only this one's work is timed.
  other.active = false;
  h.active = true;
  h.wake.notify(sc_core::SC_ZERO_TIME);
  sc_core::sc_start(h.period());  // into the frame rhythm
  for (auto _ : state) sc_core::sc_start(h.period());
  h.active = false;
  state.counters["keypoints"] =
      h.shared.stats.to_json()["ip"]["keypoints_per_frame"]["mean"].get<double>();
}
BENCHMARK(BM_HoofrExtractModelPerFrame)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond);

void BM_HoofrMatchModelPerCommand(benchmark::State& state) {
  MatchHarness& h =
      state.range(0) == 640 ? Harnesses::get().match_vga : Harnesses::get().match_720p;
  for (auto _ : state) h.command();
  state.counters["queries"] = static_cast<double>(h.queries);
  state.counters["comparisons"] = static_cast<double>(h.comparisons);
}
BENCHMARK(BM_HoofrMatchModelPerCommand)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond);

}  // namespace
