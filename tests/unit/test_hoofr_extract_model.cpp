// The HOOFR extractor model on its own: camera -> IP -> AXI DMA (S2MM,
// simple mode) -> memory, driven through the registers as the firmware
// drives them. The lists in memory equal the core (itself equal to the
// OpenCV-built reference, test_hoofr_extract_core.cpp); each cell row's
// records enter the buffer at the time the README's formula gives; the
// per-frame and per-cell overflows, a full buffer and pixel mode.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_extract/model.h"
#include "model_fixtures.h"
#include "tests/support/csv.h"
#include "tests/support/device_bench.h"
#include "tests/support/image_sources.h"
#include "tests/support/image_view.h"
#include "tests/support/shared_data.h"
#include "vp/camera/camera.h"
#include "vp/camera/synthetic_scene.h"
#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/axi_dma/regs.h"

namespace fs = std::filesystem;

namespace {

using test::view;

struct Setting {
  uint32_t threshold = 7, top_k = 10;
};

// A camera whose frames leave 16 blanking pixels per line and 10 lines.
vp::CameraConfig camera_for(const cv::Mat& image, const std::string& mode = "line") {
  vp::CameraConfig c;
  c.width = static_cast<uint64_t>(image.cols);
  c.height = static_cast<uint64_t>(image.rows);
  c.h_total = c.width + 16;
  c.v_total = c.height + 10;
  c.pclk_hz = vp::Frequency{25000000};  // 40 ns exactly
  c.start = vp::Duration::from_us(1);
  c.mode = mode;
  return c;
}

vp::HoofrExtractConfig ip_config(uint64_t max_keypoints = 3360, uint64_t buffer = 24576) {
  vp::HoofrExtractConfig c;
  c.enabled = true;
  c.max_keypoints = max_keypoints;
  c.record_buffer = vp::ByteSize{buffer};
  return c;
}

int drivers_running = 0;  // the simulation stops when the last armed driver is done

// Camera, IP, DMA and memory; a driver thread that programs one setting per
// frame, arms the DMA for the frame's list and keeps each list it gets.
struct Chain : sc_core::sc_module {
  test::CameraRig shared;
  vp::StatsRegistry& stats = shared.stats;
  vp::FrameTable& frames = shared.frames;
  vp::Camera& camera = shared.camera;
  vp::HoofrExtractIp ip;
  vp::AxiDma dma;
  test::AtMemory memory;
  test::TestInitiator ip_regs{"ip_regs"}, dma_regs{"dma_regs"};
  std::vector<Setting> settings;
  bool arm = true;
  std::vector<std::vector<hoofr_record>> lists;  // per frame, the end record last
  std::vector<vp::HoofrExtractIp::RecordTiming> timings;
  int ip_interrupts = 0;
  sc_core::sc_event list_done;

  Chain(sc_core::sc_module_name n, const vp::CameraConfig& cam, std::vector<cv::Mat> images,
        std::vector<Setting> per_frame, const vp::HoofrExtractConfig& config = ip_config())
      : sc_module(n),
        shared("camera", cam, std::make_unique<test::ImageList>(std::move(images))),
        ip("ip", shared.services, config, cam),
        dma("dma", shared.services, dma_config(), 8),
        memory("memory", (config.max_keypoints + 1) * HOOFR_RECORD_BYTES),
        settings(std::move(per_frame)) {
    camera.subscribe(ip);
    dma.take_s2mm_stream_from(ip.output);
    dma.master.socket.bind(memory.socket);
    ip_regs.socket.bind(ip.socket);
    dma_regs.socket.bind(dma.socket);
    dma.irq_s2mm.connect([this] { list_done.notify(sc_core::SC_ZERO_TIME); });
    ip.irq.connect([this] { ++ip_interrupts; });
    ip.on_record_in_memory() = [this](const vp::HoofrExtractIp::RecordTiming& t) {
      timings.push_back(t);
    };
    ++drivers_running;
    SC_HAS_PROCESS(Chain);
    SC_THREAD(driver);
  }
  static vp::DmaConfig dma_config() {
    vp::DmaConfig c;
    c.enabled = true;
    c.scatter_gather = false;
    return c;
  }
  uint32_t reg(test::TestInitiator& side, bool write, uint32_t offset, uint32_t value = 0) {
    tlm::tlm_response_status status;
    side.access(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND, offset,
                reinterpret_cast<uint8_t*>(&value), 4, &status);
    EXPECT_EQ(status, tlm::TLM_OK_RESPONSE) << "register " << offset;
    return value;
  }
  uint32_t ip_reg(uint32_t offset) { return reg(ip_regs, false, offset); }
  void driver() {
    reg(dma_regs, true, DMA_S2MM + DMA_CR, DMA_CR_RS | DMA_CR_IOC_IRQ_EN);
    for (const Setting& s : settings) {
      // Taken at the next start of frame: the previous list ended before the blanking.
      reg(ip_regs, true, HOOFR_EXTRACT_THRESHOLD, s.threshold);
      reg(ip_regs, true, HOOFR_EXTRACT_TOP_K, s.top_k);
      reg(ip_regs, true, HOOFR_EXTRACT_CONTROL,
          HOOFR_EXTRACT_CONTROL_ENABLE | HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW);
      if (!arm) return;
      reg(dma_regs, true, DMA_S2MM + DMA_ADDR, 0);
      reg(dma_regs, true, DMA_S2MM + DMA_LENGTH, static_cast<uint32_t>(memory.bytes.size()));
      wait(list_done);
      read_list();
    }
    reg(ip_regs, true, HOOFR_EXTRACT_CONTROL, 0);
    if (--drivers_running == 0) sc_core::sc_stop();
  }
  void read_list() {
    const uint32_t bytes = reg(dma_regs, false, DMA_S2MM + DMA_LENGTH);
    std::vector<hoofr_record> list(bytes / HOOFR_RECORD_BYTES);
    std::memcpy(list.data(), memory.bytes.data(), list.size() * HOOFR_RECORD_BYTES);
    lists.push_back(std::move(list));
  }
};

// Until the chains' drivers are done (sc_stop), at most 5 s simulated: a
// driver left waiting fails its test's checks instead of running forever.
void run_to_the_end() {
  sc_core::sc_start(sc_core::sc_time(5, sc_core::SC_SEC));
}

hoofr::Config core_config(const Setting& s) {
  hoofr::Config c;
  c.threshold = static_cast<int>(s.threshold);
  c.top_k = static_cast<int>(s.top_k);
  return c;
}

// The list of frame `n` against the core on the same image and setting.
void expect_list_equals_core(const std::vector<hoofr_record>& list, const cv::Mat& image,
                             const Setting& s, uint64_t n, const std::string& what) {
  const auto reference = hoofr::extract(view(image), core_config(s));
  ASSERT_EQ(list.size(), reference.size() + 1) << what << " top_k " << s.top_k;
  const hoofr_record& end = list.back();
  EXPECT_EQ(end.kind, HOOFR_KIND_END);
  EXPECT_EQ(end.cell, 0xFFFF);
  EXPECT_EQ(end.u.end.frame, n);
  EXPECT_EQ(end.u.end.keypoints, reference.size());
  EXPECT_EQ(end.u.end.dropped + end.u.end.lost, 0u);
  for (size_t i = 0; i < reference.size(); ++i) {
    const hoofr_record& r = list[i];
    const hoofr::Keypoint& k = reference[i];
    ASSERT_EQ(r.kind, HOOFR_KIND_KEYPOINT) << what << " #" << i;
    ASSERT_EQ(r.x, k.x) << what << " #" << i;
    ASSERT_EQ(r.y, k.y) << what << " #" << i;
    ASSERT_EQ(r.cell, k.cell) << what << " #" << i;
    ASSERT_EQ(r.u.keypoint.response, k.response) << what << " #" << i;
    ASSERT_EQ(std::memcmp(r.u.keypoint.descriptor, k.descriptor.data(), 32), 0)
        << what << " #" << i;
  }
}

// 160 x 120, dark, with bright single pixels: each an isolated FAST corner.
cv::Mat dots(const std::vector<cv::Point>& at, int width = 160, int height = 120) {
  cv::Mat m(height, width, CV_8UC1, cv::Scalar(50));
  for (const cv::Point& p : at) m.at<uint8_t>(p) = 200;
  return m;
}

}  // namespace

TEST(HoofrExtractModel, ListsInMemoryEqualTheCoreOnSyntheticFrames) {
  // 20 synthetic VGA frames through one chain, the top-K at 10 (every
  // candidate) and 3 in turn, the threshold 7 and 20.
  const vp::SyntheticScene scene("room_box", 3);
  const auto k = vp::PinholeIntrinsics::from_fov(640, 480, 60);
  std::vector<cv::Mat> images;
  std::vector<Setting> settings;
  for (int n = 0; n < 20; ++n) {
    cv::Mat grey, depth;
    scene.render(vp::Trajectory(n % 2 ? "shake" : "circle", 0.5, 3).at(0.1 * n), k, grey, depth);
    images.push_back(grey);
    settings.push_back({n % 4 == 3 ? 20u : 7u, n % 2 ? 3u : 10u});
  }
  Chain chain("chain", camera_for(images[0]), images, settings);
  run_to_the_end();
  ASSERT_EQ(chain.lists.size(), 20u);
  for (size_t n = 0; n < 20; ++n)
    expect_list_equals_core(chain.lists[n], images[n], settings[n], n,
                            "synthetic frame " + std::to_string(n));
}

TEST(HoofrExtractModel, ListsInMemoryEqualTheCoreOnTheSampleImages) {
  const fs::path dir = test::shared_images();
  SLAMVP_NEEDS_DIRECTORY(dir);
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir)) paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  std::vector<std::unique_ptr<Chain>> chains;
  std::vector<cv::Mat> images;
  std::vector<std::string> names;
  for (const fs::path& p : paths) {
    cv::Mat grey = cv::imread(p.string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty() || !hoofr::grid_problem(grey.cols, grey.rows, {}).empty()) continue;
    chains.push_back(std::make_unique<Chain>(("chain" + std::to_string(images.size())).c_str(),
                                             camera_for(grey), std::vector<cv::Mat>{grey},
                                             std::vector<Setting>{{7, 10}}));
    images.push_back(grey);
    names.push_back(p.filename().string());
  }
  ASSERT_FALSE(images.empty());
  run_to_the_end();
  for (size_t i = 0; i < chains.size(); ++i) {
    ASSERT_EQ(chains[i]->lists.size(), 1u) << names[i];
    expect_list_equals_core(chains[i]->lists[0], images[i], {7, 10}, 0, names[i]);
  }
}

TEST(HoofrExtractModel, EachCellRowEntersTheBufferAtItsLastDecisionPlusThePipeline) {
  // 160 x 120: the region 98 x 58 inside the 31-pixel border; cell row cy
  // starts at row 31 + ceil(cy * 58 / 14): row 0 is rows 31..35, row 13 rows
  // 85..88. A cell row's last keypoint could be at column 160 - 32 = 128,
  // its descriptor's last pixel 30 further: (158, last row + 30). Dots at
  // (40, 33) (cell row 0: decided at (158, 65)) and (100, 86) (cell row 13:
  // (158, 118), the end record with it).
  const cv::Mat image = dots({{40, 33}, {100, 86}});
  const vp::CameraConfig cam = camera_for(image);  // 176 x 130 clocks of 40 ns, from 1 us
  Chain chain("chain", cam, {image}, {{7, 10}, {7, 10}});
  run_to_the_end();
  ASSERT_EQ(chain.lists.size(), 2u);
  ASSERT_EQ(chain.timings.size(), 6u);  // 2 keypoints + the end record, per frame
  EXPECT_EQ(chain.ip.decision_x(), 158u);
  EXPECT_EQ(chain.ip.decision_y(0), 65u);
  EXPECT_EQ(chain.ip.decision_y(13), 118u);
  const uint64_t latency = ip_config().pipeline_latency, frame_clocks = 176 * 130;
  const uint64_t rows[3] = {65, 118, 118};
  for (size_t i = 0; i < chain.timings.size(); ++i) {
    const auto& t = chain.timings[i];
    const uint64_t n = i / 3;
    EXPECT_EQ(t.frame, n);
    EXPECT_EQ(t.record.kind, i % 3 == 2 ? HOOFR_KIND_END : HOOFR_KIND_KEYPOINT);
    const uint64_t clocks = n * frame_clocks + rows[i % 3] * 176 + 158 + latency;
    EXPECT_EQ(vp::to_ps(t.entered), 1000000 + clocks * 40000) << "record " << i;
    EXPECT_GT(t.in_memory, t.entered);
  }
  EXPECT_EQ(chain.timings[0].record.x, 40);
  EXPECT_EQ(chain.timings[0].record.cell, 24 * 0 + (40 - 31) * 24 / 98);
  EXPECT_EQ(chain.timings[1].record.cell, 24 * 13 + (100 - 31) * 24 / 98);
  // The first cell row's keypoint is in memory long before the frame has
  // been read out (its last line, 119).
  EXPECT_LT(chain.timings[0].in_memory, chain.camera.pixel_time(0, 119, 0));
  const std::string csv = chain.frames.csv();
  for (size_t n = 0; n < 2; ++n) {
    const double last_ns = chain.timings[3 * n + 1].in_memory.to_seconds() * 1e9;
    EXPECT_NEAR(std::stod(test::csv_cell(csv, n, "t_keypoints_ns")), last_ns, 0.0005);
    EXPECT_EQ(test::csv_cell(csv, n, "keypoints"), "2");
  }
}

TEST(HoofrExtractModel, MaxKeypointsKeepsTheFirstInOutputOrderAndSaysSo) {
  // Five dots in five cell rows, at most two sent: the first two cell rows'
  // keypoints; the end record flags the overflow and counts three dropped.
  const cv::Mat image = dots({{40, 33}, {60, 45}, {80, 57}, {100, 69}, {120, 81}});
  Chain chain("chain", camera_for(image), {image}, {{7, 10}}, ip_config(2));
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_ID), HOOFR_EXTRACT_ID_VALUE);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_MAX_KEYPOINTS), 2u);
  run_to_the_end();
  ASSERT_EQ(chain.lists.size(), 1u);
  const auto& list = chain.lists[0];
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].y, 33);
  EXPECT_EQ(list[1].y, 45);
  EXPECT_EQ(list[2].kind, HOOFR_KIND_END);
  EXPECT_EQ(list[2].flags, HOOFR_END_OVERFLOW);
  EXPECT_EQ(list[2].u.end.keypoints, 2u);
  EXPECT_EQ(list[2].u.end.corners, 5u);
  EXPECT_EQ(list[2].u.end.dropped, 3u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_STATUS), HOOFR_EXTRACT_STATUS_OVERFLOW);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_KEYPOINTS), 2u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_DROPPED), 3u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_FRAMES), 1u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_IRQ_STATUS),
            HOOFR_EXTRACT_IRQ_FRAME | HOOFR_EXTRACT_IRQ_OVERFLOW);
  EXPECT_EQ(chain.ip_interrupts, 1);  // the overflow's (the frame interrupt is not enabled)
  EXPECT_EQ(chain.stats.to_json()["ip"]["dropped"], 3);
}

TEST(HoofrExtractModel, AFullCellKeepsItsFirstCornersAndTheTopKOfThem) {
  // VGA: cell (0, 0) is x 31..54, y 31..59. Thirty dots 4 pixels apart in
  // it, brighter left to right and down (so their responses differ): the
  // cell keeps its first 10 in raster order (FULL_CELLS 1, CELL_FULL), and
  // with TOP_K 3 the three of those with the highest responses.
  std::vector<cv::Point> at;
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(50));
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 6; ++i) {
      image.at<uint8_t>(33 + 5 * j, 32 + 4 * i) = static_cast<uint8_t>(120 + 4 * (6 * j + i));
      at.push_back({32 + 4 * i, 33 + 5 * j});
    }
  Chain chain("chain", camera_for(image), {image, image}, {{7, 10}, {7, 3}});
  run_to_the_end();
  ASSERT_EQ(chain.lists.size(), 2u);
  ASSERT_EQ(chain.lists[0].size(), 11u);
  for (size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(chain.lists[0][i].x, at[i].x) << i;
    EXPECT_EQ(chain.lists[0][i].y, at[i].y) << i;
    EXPECT_EQ(chain.lists[0][i].cell, 0) << i;
  }
  const hoofr_record& end = chain.lists[0].back();
  EXPECT_EQ(end.flags, HOOFR_END_CELL_FULL);
  EXPECT_EQ(end.u.end.corners, 30u);
  EXPECT_EQ(end.u.end.full_cells, 1u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_CORNERS), 30u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_FULL_CELLS), 1u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_STATUS), HOOFR_EXTRACT_STATUS_CELL_FULL);
  // TOP_K 3: the three highest responses of the ten, still in raster order.
  std::vector<std::pair<int64_t, size_t>> ranked;
  for (size_t i = 0; i < 10; ++i) ranked.push_back({chain.lists[0][i].u.keypoint.response, i});
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  ASSERT_EQ(chain.lists[1].size(), 4u);
  std::vector<size_t> kept = {ranked[0].second, ranked[1].second, ranked[2].second};
  std::sort(kept.begin(), kept.end());
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(chain.lists[1][i].x, at[kept[i]].x) << i;
  EXPECT_NE(kept, (std::vector<size_t>{0, 1, 2}));  // the responses, not the order, chose
}

TEST(HoofrExtractModel, AFullBufferLosesKeypointsButKeepsRoomForTheEndRecord) {
  // A buffer of two records and a DMA armed only after the frame: the first
  // keypoint is kept, the next two lost, the end record fits.
  const cv::Mat image = dots({{40, 33}, {60, 45}, {80, 57}});
  Chain chain("chain", camera_for(image), {image}, {{7, 10}}, ip_config(100, 96));
  chain.arm = false;
  // Frame 0's end record enters at 1 us + (118 * 176 + 158 + 17) x 40 ns =
  // 838.76 us; frame 1 starts at 1 us + 176 x 130 x 40 ns = 916.2 us.
  sc_core::sc_start(sc_core::sc_time(880, sc_core::SC_US));
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_ADDR, 0);
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_LENGTH, 1024);
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_US));
  chain.read_list();
  ASSERT_EQ(chain.lists[0].size(), 2u);
  EXPECT_EQ(chain.lists[0][0].x, 40);
  EXPECT_EQ(chain.lists[0][1].flags, HOOFR_END_LOST);
  EXPECT_EQ(chain.lists[0][1].u.end.lost, 2u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_LOST), 2u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_STATUS), HOOFR_EXTRACT_STATUS_LOST);
}

TEST(HoofrExtractModel, OverflowIsRaisedOnceAFrameWhetherLostOrDroppedComesFirst) {
  // A buffer of two records, at most two keypoints, the DMA armed mid-frame.
  // Dots in cell rows 0, 3, 6 and 9 (rows 31..35, 44..47, 56..59, 69..72),
  // decided at 1 us + ((last row + 30) x 176 + 158 + 17) x 40 ns: (40, 33)
  // at 465.6 us is sent, (60, 45) at 550.08 us is lost (it would leave no
  // room for the end record), the DMA armed at 600 us drains the first,
  // (80, 57) at 634.56 us is sent, (100, 69) at 726.08 us is dropped (the
  // limit). One OVERFLOW interrupt for the frame, at the loss.
  const cv::Mat image = dots({{40, 33}, {60, 45}, {80, 57}, {100, 69}});
  Chain chain("chain", camera_for(image), {image}, {{7, 10}}, ip_config(2, 96));
  chain.arm = false;
  sc_core::sc_start(sc_core::sc_time(551, sc_core::SC_US));
  EXPECT_EQ(chain.ip_interrupts, 1);  // at the loss
  sc_core::sc_start(sc_core::sc_time(49, sc_core::SC_US));
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_ADDR, 0);
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_LENGTH, 1024);
  sc_core::sc_start(sc_core::sc_time(280, sc_core::SC_US));  // to 880 us, before frame 1
  chain.read_list();
  ASSERT_EQ(chain.lists[0].size(), 3u);
  EXPECT_EQ(chain.lists[0][0].y, 33);
  EXPECT_EQ(chain.lists[0][1].y, 57);
  EXPECT_EQ(chain.lists[0][2].flags, HOOFR_END_OVERFLOW | HOOFR_END_LOST);
  EXPECT_EQ(chain.lists[0][2].u.end.keypoints, 2u);
  EXPECT_EQ(chain.lists[0][2].u.end.lost, 1u);
  EXPECT_EQ(chain.lists[0][2].u.end.dropped, 1u);
  EXPECT_EQ(chain.ip_reg(HOOFR_EXTRACT_STATUS),
            HOOFR_EXTRACT_STATUS_OVERFLOW | HOOFR_EXTRACT_STATUS_LOST);
  EXPECT_EQ(chain.ip_interrupts, 1);  // not again at the drop
}

TEST(HoofrExtractModel, PixelModeGivesTheSameRecordsAtTheSameTimes) {
  const vp::SyntheticScene scene("room_box", 3);
  cv::Mat grey, depth;
  scene.render(vp::Trajectory("circle", 0.5, 3).at(0.3),
               vp::PinholeIntrinsics::from_fov(200, 150, 60), grey, depth);
  Chain line("line", camera_for(grey, "line"), {grey}, {{7, 10}, {7, 2}});
  Chain pixel("pixel", camera_for(grey, "pixel"), {grey}, {{7, 10}, {7, 2}});
  run_to_the_end();
  ASSERT_EQ(line.timings.size(), pixel.timings.size());
  ASSERT_GT(line.timings.size(), 20u);
  for (size_t i = 0; i < line.timings.size(); ++i) {
    EXPECT_EQ(std::memcmp(&line.timings[i].record, &pixel.timings[i].record, 48), 0) << i;
    EXPECT_EQ(line.timings[i].entered, pixel.timings[i].entered) << i;
    EXPECT_EQ(line.timings[i].in_memory, pixel.timings[i].in_memory) << i;
  }
}

TEST(HoofrExtractModel, RegistersFollowTheirTableWithTheScenariosResetValues) {
  test::ServiceSet shared;
  vp::HoofrExtractConfig config = ip_config(700);
  config.threshold = 12;
  config.top_k = 4;
  vp::CameraConfig cam;
  cam.width = 640;
  cam.height = 480;
  vp::HoofrExtractIp ip("ip", shared.services, config, cam);
  test::RegisterPort cpu(ip);
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  test::expect_register_table_behaviour(ip, cpu,
                                        {{HOOFR_EXTRACT_THRESHOLD, 12},
                                         {HOOFR_EXTRACT_TOP_K, 4},
                                         {HOOFR_EXTRACT_MAX_KEYPOINTS, 700},
                                         {HOOFR_EXTRACT_GRID, HOOFR_GRID_VALUE(24, 14, 10, 31)}});
}

TEST(HoofrExtractModel, LineBuffersAreSixtyLinesOfTheFrameEachItsOwnBram18) {
  // A keypoint's descriptor reads 61 rows (30 above and below): 60 line
  // buffers and the line arriving; each is read every clock, so each is at
  // least one BRAM18 (2 KiB x 9 bits).
  test::ServiceSet shared;
  for (const auto& [width, bytes, bram] :
       {std::tuple{640u, 38400u, 60u}, {1280u, 76800u, 60u}, {2100u, 126000u, 120u}}) {
    vp::CameraConfig cam;
    cam.width = width;
    cam.height = 480;
    vp::HoofrExtractIp ip(("ip" + std::to_string(width)).c_str(), shared.services, ip_config(),
                          cam);
    EXPECT_EQ(ip.line_buffer_bytes(), bytes) << width;
    EXPECT_EQ(ip.line_buffer_bram18(), bram) << width;
    const nlohmann::json j = shared.stats.to_json()["ips"]["ip" + std::to_string(width)];
    EXPECT_EQ(j["line_buffer_bytes"], bytes);
    EXPECT_EQ(j["record_buffer_bram18"], 12);  // 24 KiB
  }
}
