// The FAST + BRIEF IP model on its own: camera -> IP -> AXI DMA (S2MM,
// simple mode) -> memory, driven through the registers as the firmware
// drives them. The lists in memory equal cv::FAST (positions and scores) and
// the core's descriptors; each record enters the stream at the time the
// README's formula gives; overflow keeps the first features in raster order.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ip/fast_brief/core.h"
#include "ip/fast_brief/model.h"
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

// Frame n is images[n % size].

struct Setting {
  int threshold;
  bool nms;
};

const std::vector<Setting>& all_settings() {
  static const std::vector<Setting> s = {{10, false}, {10, true},  {20, false},
                                         {20, true},  {40, false}, {40, true}};
  return s;
}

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

vp::FastBriefConfig ip_config(uint64_t max_features = 65535, uint64_t fifo = 2048) {
  vp::FastBriefConfig c;
  c.enabled = true;
  c.max_features = max_features;
  c.fifo = vp::ByteSize{fifo};
  return c;
}

// Camera, IP, DMA and memory; a driver thread that programs one setting per
// frame, arms the DMA for the frame's list and keeps each list it gets.
int drivers_running = 0;  // the simulation stops when the last armed driver is done

struct Chain : sc_core::sc_module {
  test::CameraRig shared;
  vp::StatsRegistry& stats = shared.stats;
  vp::FrameTable& frames = shared.frames;
  vp::Camera& camera = shared.camera;
  vp::FastBriefIp ip;
  vp::AxiDma dma;
  test::AtMemory memory;
  test::TestInitiator ip_regs{"ip_regs"}, dma_regs{"dma_regs"};
  std::vector<Setting> settings;
  bool arm = true;                                    // the driver arms the DMA for each frame
  std::vector<std::vector<fast_brief_record>> lists;  // per frame, the end record last
  std::vector<vp::FastBriefIp::RecordTiming> timings;
  int ip_interrupts = 0;
  sc_core::sc_event list_done;

  Chain(sc_core::sc_module_name n, const vp::CameraConfig& cam, std::vector<cv::Mat> images,
        std::vector<Setting> per_frame, const vp::FastBriefConfig& config = ip_config())
      : sc_module(n),
        shared("camera", cam, std::make_unique<test::ImageList>(std::move(images))),
        ip("ip", shared.services, config, cam),
        dma("dma", shared.services, dma_config(), 8),
        memory("memory", (config.max_features + 1) * FAST_BRIEF_RECORD_BYTES),
        settings(std::move(per_frame)) {
    camera.subscribe(ip);
    dma.take_s2mm_stream_from(ip.output);
    dma.master.socket.bind(memory.socket);
    ip_regs.socket.bind(ip.socket);
    dma_regs.socket.bind(dma.socket);
    dma.irq_s2mm.connect([this] { list_done.notify(sc_core::SC_ZERO_TIME); });
    ip.irq.connect([this] { ++ip_interrupts; });
    ip.on_record_in_memory() = [this](const vp::FastBriefIp::RecordTiming& t) {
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
      // Taken at the next start of frame: the previous list ended in the blanking.
      reg(ip_regs, true, FAST_BRIEF_THRESHOLD, static_cast<uint32_t>(s.threshold));
      reg(ip_regs, true, FAST_BRIEF_CONTROL,
          FAST_BRIEF_CONTROL_ENABLE | (s.nms ? FAST_BRIEF_CONTROL_NMS : 0u) |
              FAST_BRIEF_CONTROL_IRQ_OVERFLOW);
      if (!arm) return;
      reg(dma_regs, true, DMA_S2MM + DMA_ADDR, 0);
      reg(dma_regs, true, DMA_S2MM + DMA_LENGTH, static_cast<uint32_t>(memory.bytes.size()));
      wait(list_done);
      read_list();
    }
    reg(ip_regs, true, FAST_BRIEF_CONTROL, 0);
    if (--drivers_running == 0) sc_core::sc_stop();
  }
  void read_list() {
    const uint32_t bytes = reg(dma_regs, false, DMA_S2MM + DMA_LENGTH);
    std::vector<fast_brief_record> list(bytes / FAST_BRIEF_RECORD_BYTES);
    std::memcpy(list.data(), memory.bytes.data(), list.size() * FAST_BRIEF_RECORD_BYTES);
    lists.push_back(std::move(list));
  }
};

// The list of frame `n` against cv::FAST and the core's BRIEF.
void expect_list_equals_opencv(const std::vector<fast_brief_record>& list, const cv::Mat& image,
                               const Setting& s, uint64_t n, const std::string& what) {
  std::vector<cv::KeyPoint> kp;
  cv::FAST(image, kp, s.threshold, s.nms, cv::FastFeatureDetector::TYPE_9_16);
  const auto reference = fast_brief::detect(view(image), s.threshold, s.nms);
  ASSERT_EQ(list.size(), kp.size() + 1) << what << " t=" << s.threshold << " nms=" << s.nms;
  const fast_brief_record& end = list.back();
  EXPECT_EQ(end.kind, FAST_BRIEF_KIND_END);
  EXPECT_EQ(end.u.end.frame, n);
  EXPECT_EQ(end.u.end.features, kp.size());
  EXPECT_EQ(end.u.end.dropped + end.u.end.lost, 0u);
  for (size_t i = 0; i < kp.size(); ++i) {
    const fast_brief_record& r = list[i];
    ASSERT_EQ(r.kind, FAST_BRIEF_KIND_FEATURE) << what << " #" << i;
    ASSERT_EQ(r.x, static_cast<int>(kp[i].pt.x)) << what << " #" << i;
    ASSERT_EQ(r.y, static_cast<int>(kp[i].pt.y)) << what << " #" << i;
    if (s.nms) {
      ASSERT_EQ(r.score, static_cast<int>(kp[i].response)) << what << " #" << i;
    }
    ASSERT_EQ(r.score, reference[i].score) << what << " #" << i;
    const fast_brief::Descriptor d = fast_brief::brief(view(image), r.x, r.y);
    ASSERT_EQ(std::memcmp(r.u.descriptor, d.data(), 16), 0) << what << " #" << i;
  }
}

// Every image once per setting, each through its own chain (their sizes differ).
void run_and_compare(const std::vector<cv::Mat>& images, const std::vector<std::string>& names,
                     bool each_image_its_chain) {
  std::vector<std::unique_ptr<Chain>> chains;
  std::vector<Setting> per_frame;
  if (each_image_its_chain) {
    for (size_t i = 0; i < images.size(); ++i)
      chains.push_back(std::make_unique<Chain>(("chain" + std::to_string(i)).c_str(),
                                               camera_for(images[i]),
                                               std::vector<cv::Mat>{images[i]}, all_settings()));
  } else {
    // One chain: frame k is image k / 6 with setting k % 6.
    std::vector<cv::Mat> frames;
    for (const cv::Mat& m : images)
      for (const Setting& s : all_settings()) {
        frames.push_back(m);
        per_frame.push_back(s);
      }
    chains.push_back(std::make_unique<Chain>("chain", camera_for(images[0]), frames, per_frame));
  }
  sc_core::sc_start();  // the drivers end; the cameras run on until starved of events
  for (size_t c = 0; c < chains.size(); ++c) {
    const Chain& chain = *chains[c];
    ASSERT_EQ(chain.lists.size(), chain.settings.size());
    for (size_t k = 0; k < chain.lists.size(); ++k) {
      const size_t image = each_image_its_chain ? c : k / all_settings().size();
      expect_list_equals_opencv(chain.lists[k], images[image], chain.settings[k], k, names[image]);
    }
  }
}

}  // namespace

TEST(FastBriefModel, ListsInMemoryEqualOpenCvOnTheSampleImages) {
  const fs::path dir = test::shared_images();
  SLAMVP_NEEDS_DIRECTORY(dir);
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir)) paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  std::vector<cv::Mat> images;
  std::vector<std::string> names;
  for (const fs::path& p : paths) {
    cv::Mat grey = cv::imread(p.string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) continue;
    images.push_back(grey);
    names.push_back(p.filename().string());
  }
  ASSERT_FALSE(images.empty());
  run_and_compare(images, names, true);
}

TEST(FastBriefModel, ListsInMemoryEqualOpenCvOnSyntheticFrames) {
  const vp::SyntheticScene scene("room_box", 3);
  const auto k = vp::PinholeIntrinsics::from_fov(640, 480, 60);
  std::vector<cv::Mat> images;
  std::vector<std::string> names;
  for (int n = 0; n < 20; ++n) {
    cv::Mat grey, depth;
    scene.render(vp::Trajectory(n % 2 ? "shake" : "circle", 0.5, 3).at(0.1 * n), k, grey, depth);
    images.push_back(grey);
    names.push_back("synthetic frame " + std::to_string(n));
  }
  run_and_compare(images, names, false);
}

namespace {

// 64 x 32, dark, with bright single pixels: each an isolated corner of score
// 149 (every circle pixel 150 darker, minus 1).
cv::Mat dots(const std::vector<cv::Point>& at) {
  cv::Mat m(32, 64, CV_8UC1, cv::Scalar(50));
  for (const cv::Point& p : at) m.at<uint8_t>(p) = 200;
  return m;
}

}  // namespace

TEST(FastBriefModel, EachRecordEntersTheStreamAtItsWindowsLastPixelPlusThePipeline) {
  // Corners at (10, 5), (40, 20), and (60, 28): the last candidate column and
  // row, decided in the blanking at (64, 32).
  const cv::Mat image = dots({{10, 5}, {40, 20}, {60, 28}});
  const vp::CameraConfig cam = camera_for(image);  // 80 x 42 clocks of 40 ns, from 1 us
  Chain chain("chain", cam, {image}, {{20, true}, {20, true}});
  sc_core::sc_start();
  ASSERT_EQ(chain.lists.size(), 2u);
  ASSERT_EQ(chain.timings.size(), 8u);  // 3 features + the end record, per frame
  const uint64_t latency = ip_config().pipeline_latency, frame_clocks = 80 * 42;
  const int expected[4][2] = {{10, 5}, {40, 20}, {60, 28}, {60, 28}};
  for (size_t i = 0; i < chain.timings.size(); ++i) {
    const auto& t = chain.timings[i];
    const uint64_t n = i / 4;
    EXPECT_EQ(t.frame, n);
    // t = start + (n * frame_clocks + (y + 4) * h_total + (x + 4) + latency) pixel clocks; the
    // end record comes with the last decision, at (width, height).
    const bool end = i % 4 == 3;
    const uint64_t x = end ? 64 : static_cast<uint64_t>(expected[i % 4][0]) + 4;
    const uint64_t y = end ? 32 : static_cast<uint64_t>(expected[i % 4][1]) + 4;
    EXPECT_EQ(t.record.kind, end ? FAST_BRIEF_KIND_END : FAST_BRIEF_KIND_FEATURE);
    if (!end) {
      EXPECT_EQ(t.record.x, expected[i % 4][0]);
      EXPECT_EQ(t.record.y, expected[i % 4][1]);
      EXPECT_EQ(t.record.score, 149);
    }
    const uint64_t clocks = n * frame_clocks + y * 80 + x + latency;
    EXPECT_EQ(vp::to_ps(t.entered), 1000000 + clocks * 40000) << "record " << i;
    // In memory: its beats of 4 bytes on the stream (10 ns DMA clocks), then
    // the memory's 10 ns to answer the write. The last feature and the end
    // record enter together and cross the stream as one burst: 12 beats.
    const uint64_t beats = i % 4 >= 2 ? 12 : 6;
    EXPECT_EQ(vp::to_ps(t.in_memory), vp::to_ps(t.entered) + (beats * 10 + 10) * 1000)
        << "record " << i;
  }
  // The first feature is in memory long before the frame has been read out
  // (its last pixel at line 31, column 63).
  const sc_core::sc_time read_out = chain.camera.pixel_time(0, 31, 63);
  EXPECT_LT(chain.timings[0].in_memory, read_out);
  // frames.csv: each frame's last feature in memory (derived above), and the count.
  const std::string csv = chain.frames.csv();
  for (size_t n = 0; n < 2; ++n) {
    const double last_feature_ns = chain.timings[4 * n + 2].in_memory.to_seconds() * 1e9;
    EXPECT_NEAR(std::stod(test::csv_cell(csv, n, "t_features_ns")), last_feature_ns, 0.0005);
    EXPECT_EQ(test::csv_cell(csv, n, "features"), "3");
  }
}

TEST(FastBriefModel, OverflowKeepsTheFirstFeaturesInRasterOrder) {
  // Ten corners, at most four sent: the first four in raster order, the end
  // record flags the overflow and counts six dropped; STATUS and the
  // overflow interrupt say so.
  std::vector<cv::Point> at;
  for (int i = 0; i < 10; ++i) at.push_back({8 + 5 * i, 6 + 2 * (i % 5)});
  const cv::Mat image = dots(at);
  Chain chain("chain", camera_for(image), {image}, {{20, true}}, ip_config(4));
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_ID), FAST_BRIEF_ID_VALUE);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_MAX_FEATURES), 4u);  // the scenario's value at reset
  sc_core::sc_start();
  ASSERT_EQ(chain.lists.size(), 1u);
  const auto& list = chain.lists[0];
  ASSERT_EQ(list.size(), 5u);
  std::vector<cv::Point> raster = at;
  std::sort(raster.begin(), raster.end(), [](const cv::Point& a, const cv::Point& b) {
    return std::tie(a.y, a.x) < std::tie(b.y, b.x);
  });
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(list[i].x, raster[i].x) << i;
    EXPECT_EQ(list[i].y, raster[i].y) << i;
  }
  EXPECT_EQ(list[4].kind, FAST_BRIEF_KIND_END);
  EXPECT_EQ(list[4].flags, FAST_BRIEF_END_OVERFLOW);
  EXPECT_EQ(list[4].u.end.features, 4u);
  EXPECT_EQ(list[4].u.end.dropped, 6u);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_STATUS), FAST_BRIEF_STATUS_OVERFLOW);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_FEATURES), 4u);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_DROPPED), 6u);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_FRAMES), 1u);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_IRQ_STATUS), FAST_BRIEF_IRQ_FRAME | FAST_BRIEF_IRQ_OVERFLOW);
  EXPECT_EQ(chain.ip_interrupts, 1);  // the overflow's (the frame interrupt is not enabled)
  // The figures go under the instance's name.
  EXPECT_EQ(chain.stats.to_json()["ip"]["dropped"], 6);
}

TEST(FastBriefModel, AFullFifoLosesFeaturesButKeepsRoomForTheEndRecord) {
  // A FIFO of two records and a DMA armed only after the frame: the first
  // feature is kept, the next ones are lost, the end record fits.
  const cv::Mat image = dots({{10, 5}, {20, 10}, {30, 15}});
  Chain chain("chain", camera_for(image), {image}, {{20, true}}, ip_config(100, 48));
  chain.arm = false;
  // Frame 0's end record enters at 1 us + (32 * 80 + 64 + 12) x 40 ns = 106.44 us;
  // frame 1 starts at 1 us + 80 x 42 x 40 ns = 135.4 us.
  sc_core::sc_start(sc_core::sc_time(120, sc_core::SC_US));
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_ADDR, 0);
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_LENGTH, 1024);
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_US));
  chain.read_list();
  ASSERT_EQ(chain.lists[0].size(), 2u);
  EXPECT_EQ(chain.lists[0][0].x, 10);
  EXPECT_EQ(chain.lists[0][1].flags, FAST_BRIEF_END_LOST);
  EXPECT_EQ(chain.lists[0][1].u.end.lost, 2u);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_LOST), 2u);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_STATUS), FAST_BRIEF_STATUS_LOST);
}

TEST(FastBriefModel, OverflowIsRaisedOnceAFrameWhetherLostOrDroppedComesFirst) {
  // A FIFO of two records, at most two features, the DMA armed mid-frame.
  // Features decide at 1 us + ((y + 4) x 80 + x + 4 + 12) x 40 ns: (10, 5) at
  // 30.84 us is sent, (20, 10) at 47.24 us is lost (it would leave no room
  // for the end record), the DMA armed at 55 us drains the first, (30, 15) at
  // 63.64 us is sent, (40, 20) at 80.04 us is dropped (the limit). One
  // OVERFLOW interrupt for the frame, at the loss.
  const cv::Mat image = dots({{10, 5}, {20, 10}, {30, 15}, {40, 20}});
  Chain chain("chain", camera_for(image), {image}, {{20, true}}, ip_config(2, 48));
  chain.arm = false;
  sc_core::sc_start(sc_core::sc_time(48, sc_core::SC_US));
  EXPECT_EQ(chain.ip_interrupts, 1);  // at the loss
  sc_core::sc_start(sc_core::sc_time(7, sc_core::SC_US));
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_ADDR, 0);
  chain.reg(chain.dma_regs, true, DMA_S2MM + DMA_LENGTH, 1024);
  sc_core::sc_start(sc_core::sc_time(65, sc_core::SC_US));  // to 120 us, before frame 1
  chain.read_list();
  ASSERT_EQ(chain.lists[0].size(), 3u);
  EXPECT_EQ(chain.lists[0][0].x, 10);
  EXPECT_EQ(chain.lists[0][1].x, 30);
  EXPECT_EQ(chain.lists[0][2].flags, FAST_BRIEF_END_OVERFLOW | FAST_BRIEF_END_LOST);
  EXPECT_EQ(chain.lists[0][2].u.end.features, 2u);
  EXPECT_EQ(chain.lists[0][2].u.end.lost, 1u);
  EXPECT_EQ(chain.lists[0][2].u.end.dropped, 1u);
  EXPECT_EQ(chain.ip_reg(FAST_BRIEF_STATUS), FAST_BRIEF_STATUS_OVERFLOW | FAST_BRIEF_STATUS_LOST);
  EXPECT_EQ(chain.ip_interrupts, 1);  // not again at the drop
}

TEST(FastBriefModel, PixelModeGivesTheSameRecordsAtTheSameTimes) {
  const vp::SyntheticScene scene("room_box", 3);
  cv::Mat grey, depth;
  scene.render(vp::Trajectory("circle", 0.5, 3).at(0.3),
               vp::PinholeIntrinsics::from_fov(160, 120, 60), grey, depth);
  Chain line("line", camera_for(grey, "line"), {grey}, {{10, true}, {10, false}});
  Chain pixel("pixel", camera_for(grey, "pixel"), {grey}, {{10, true}, {10, false}});
  sc_core::sc_start();
  ASSERT_EQ(line.timings.size(), pixel.timings.size());
  ASSERT_GT(line.timings.size(), 10u);
  for (size_t i = 0; i < line.timings.size(); ++i) {
    EXPECT_EQ(std::memcmp(&line.timings[i].record, &pixel.timings[i].record, 24), 0) << i;
    EXPECT_EQ(line.timings[i].entered, pixel.timings[i].entered) << i;
    EXPECT_EQ(line.timings[i].in_memory, pixel.timings[i].in_memory) << i;
  }
}

TEST(FastBriefModel, RegistersFollowTheirTableWithTheScenariosResetValues) {
  test::ServiceSet shared;
  vp::FastBriefConfig config = ip_config(700);
  config.threshold = 33;
  vp::FastBriefIp ip("ip", shared.services, config, vp::CameraConfig{});
  test::RegisterPort cpu(ip);
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  test::expect_register_table_behaviour(ip, cpu,
                                        {{FAST_BRIEF_CONTROL, FAST_BRIEF_CONTROL_NMS},
                                         {FAST_BRIEF_THRESHOLD, 33},
                                         {FAST_BRIEF_MAX_FEATURES, 700}});
}

TEST(FastBriefModel, TwoInstancesKeepTheirFiguresApart) {
  test::ServiceSet shared;
  vp::FastBriefIp left("left", shared.services, ip_config(), vp::CameraConfig{});
  vp::FastBriefIp right("right", shared.services, ip_config(), vp::CameraConfig{});
  const nlohmann::json j = shared.stats.to_json();
  EXPECT_TRUE(j.contains("left") && j["left"].contains("features"));
  EXPECT_TRUE(j.contains("right") && j["right"].contains("features"));
}
