// The correlator IP model on the camera's stream, through its registers:
// slots loaded and armed between frames, each result readable from the
// time the README's formula gives and equal to the core's, the DONE
// interrupt with the last one; the scheduler serving more slots than cores.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "ip/correlator/core.h"
#include "ip/correlator/model.h"
#include "model_fixtures.h"
#include "tests/support/device_bench.h"
#include "tests/support/image_sources.h"
#include "tests/support/image_view.h"
#include "vp/camera/camera.h"
#include "vp/camera/synthetic_scene.h"

namespace {

using test::view;

cv::Mat scene_image() {
  cv::Mat grey, depth;
  vp::SyntheticScene("room_box", 4)
      .render(vp::Trajectory("circle", 0.5, 4).at(0.7), vp::PinholeIntrinsics::from_fov(64, 48, 60),
              grey, depth);
  return grey;
}

// 64 x 48 in 80 x 56 clocks of 40 ns, from 1 us.
vp::CameraConfig small_camera() {
  return test::small_camera(64, 48, 80, 56);
}

struct Bench {
  cv::Mat image;
  test::CameraRig shared;
  vp::Camera& camera = shared.camera;
  vp::CorrelatorIp ip;
  test::TestInitiator regs;
  int interrupts = 0;
  Bench(const std::string& name, const vp::CorrelatorConfig& c, cv::Mat img)
      : image(img),
        shared(name + "_camera", small_camera(), std::make_unique<test::ImageList>(img)),
        ip((name + "_ip").c_str(), shared.services, c, small_camera()),
        regs((name + "_regs").c_str()) {
    camera.subscribe(ip);
    regs.socket.bind(ip.socket);
    ip.irq.connect([this] { ++interrupts; });
  }
  uint32_t reg(bool write, uint32_t offset, uint32_t value = 0) {
    tlm::tlm_response_status status;
    regs.access(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND, offset,
                reinterpret_cast<uint8_t*>(&value), 4, &status);
    EXPECT_EQ(status, tlm::TLM_OK_RESPONSE) << "register " << offset;
    return value;
  }
  void load(unsigned s, const correlator::Slot& slot) {
    for (uint32_t k = 0; k < 4; ++k) {
      uint32_t word;
      std::memcpy(&word, slot.descriptor.data() + 4 * k, 4);
      reg(true, CORR_SLOT(s) + CORR_SLOT_DESCRIPTOR(k), word);
    }
    auto pack = [](int x, int y) {
      return static_cast<uint32_t>(static_cast<uint16_t>(x)) |
             (static_cast<uint32_t>(static_cast<uint16_t>(y)) << 16);
    };
    reg(true, CORR_SLOT(s) + CORR_SLOT_TOP_LEFT, pack(slot.window.x0, slot.window.y0));
    reg(true, CORR_SLOT(s) + CORR_SLOT_BOTTOM_RIGHT, pack(slot.window.x1, slot.window.y1));
    reg(true, CORR_SLOT(s) + CORR_SLOT_CONTROL, slot.enabled ? CORR_SLOT_ENABLE : 0u);
  }
  correlator::Result result(unsigned s) {
    const uint32_t r = reg(false, CORR_SLOT(s) + CORR_SLOT_RESULT);
    const uint32_t xy = reg(false, CORR_SLOT(s) + CORR_SLOT_RESULT_XY);
    if (!(r & CORR_RESULT_VALID)) return {};
    return {true, static_cast<int>(r & 0xFF), static_cast<int>(xy & 0xFFFF),
            static_cast<int>(xy >> 16)};
  }
};

correlator::Slot slot_at(const cv::Mat& image, int x0, int y0, int x1, int y1, int from_x,
                         int from_y) {
  correlator::Slot s;
  s.enabled = true;
  s.window = {x0, y0, x1, y1};
  s.descriptor = fast_brief::brief(view(image), from_x, from_y);
  return s;
}

sc_core::sc_time clocks(uint64_t n) {
  return sc_core::sc_time(1, sc_core::SC_US) +
         static_cast<double>(n) * sc_core::sc_time(40, sc_core::SC_NS);
}

}  // namespace

TEST(CorrelatorModel, AResultIsReadableFromItsWindowsLastPixelPlusThePipeline) {
  vp::CorrelatorConfig c;
  c.enabled = true;  // lut6: 1 + 5 + 1 = 7 clocks of pipeline
  Bench b("b", c, scene_image());
  EXPECT_EQ(b.reg(false, CORR_ID), CORR_ID_VALUE);
  EXPECT_EQ(b.ip.latency_clocks(), 7u);
  const correlator::Slot s0 = slot_at(b.image, 10, 5, 20, 12, 15, 9);
  const correlator::Slot s1 = slot_at(b.image, 50, 30, 70, 60, 55, 40);  // cut by the border
  b.load(0, s0);
  b.load(3, s1);
  b.reg(true, CORR_CONTROL, CORR_CONTROL_ARM | CORR_CONTROL_IRQ_DONE);
  EXPECT_EQ(b.reg(false, CORR_STATUS), CORR_STATUS_ARMED);
  const auto expected = correlator::correlate(view(b.image), {s0, s1});
  // Slot 0: its last pixel (20, 12) is decided at (24, 16): 16 x 80 + 24 + 7 clocks after 1 us.
  const sc_core::sc_time ready0 = clocks(16 * 80 + 24 + 7);
  // Slot 3: cut to (63, 47), decided at (67, 51) in the blanking.
  const sc_core::sc_time ready3 = clocks(51 * 80 + 67 + 7);
  sc_core::sc_start(ready0 - sc_core::sc_time(1, sc_core::SC_PS));
  EXPECT_EQ(b.reg(false, CORR_STATUS), CORR_STATUS_BUSY);
  EXPECT_FALSE(b.result(0).valid);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_PS));
  EXPECT_EQ(b.result(0), expected[0]);
  EXPECT_FALSE(b.result(3).valid);
  EXPECT_EQ(b.interrupts, 0);
  sc_core::sc_start(ready3 - sc_core::sc_time_stamp() - sc_core::sc_time(1, sc_core::SC_PS));
  EXPECT_FALSE(b.result(3).valid);
  sc_core::sc_start(sc_core::sc_time(2, sc_core::SC_PS));  // past the result and its interrupt
  EXPECT_EQ(b.result(3), expected[1]);
  EXPECT_EQ(b.interrupts, 1);  // DONE with the last result
  EXPECT_EQ(b.reg(false, CORR_STATUS), CORR_STATUS_DONE);
  EXPECT_EQ(b.reg(false, CORR_IRQ_STATUS), CORR_IRQ_DONE);
  EXPECT_EQ(b.reg(false, CORR_ACTIVE), 2u);
  EXPECT_EQ(b.reg(false, CORR_SLOT(0) + CORR_SLOT_CORE), 0u);
  EXPECT_EQ(b.reg(false, CORR_SLOT(3) + CORR_SLOT_CORE), 1u);
  EXPECT_EQ(expected[0].distance, 0);  // the descriptor of a pixel in its window
  // The frame's figures: two slots served, the pixels of both windows (slot
  // 3's cut to the image: 14 x 18), the last result ready3 after the frame's start (1 us).
  const nlohmann::json m = b.shared.stats.to_json()["b_ip"];
  EXPECT_EQ(m["frames"], 1);
  EXPECT_EQ(m["active_per_frame"]["max"], 2.0);
  EXPECT_EQ(m["window_pixels"]["max"], 11.0 * 8.0 + 14.0 * 18.0);
  EXPECT_NEAR(m["result_time_ms"]["max"].get<double>(),
              (ready3 - sc_core::sc_time(1, sc_core::SC_US)).to_seconds() * 1e3, 1e-12);
  // Not armed again: the next frame leaves the results as they are.
  sc_core::sc_start(clocks(2 * 80 * 56) - sc_core::sc_time_stamp());
  EXPECT_EQ(b.result(0), expected[0]);
  EXPECT_EQ(b.reg(false, CORR_FRAME_ID), 0u);
}

TEST(CorrelatorModel, TheSchedulerServesMoreSlotsThanCoresWithTheSameResults) {
  // Five windows whose row bands overlap their neighbours' only: two cores
  // with the scheduler serve them all (alternating), as five cores without
  // it do, with the same results. Then a window over rows 0..30 takes a core
  // other windows needed: they find none.
  const cv::Mat image = scene_image();
  vp::CorrelatorConfig two;
  two.enabled = true;
  two.n = 2;
  two.scheduler = true;
  vp::CorrelatorConfig five = two;
  five.n = 5;
  five.scheduler = false;
  Bench a("a", two, image), b("b", five, image);
  std::vector<correlator::Slot> slots;
  for (int band = 0; band < 5; ++band)
    slots.push_back(slot_at(image, 5 + 10 * band, 6 * band, 20 + 10 * band, 6 * band + 9,
                            10 + 10 * band, 6 * band + 3));
  for (unsigned s = 0; s < slots.size(); ++s) {
    a.load(s, slots[s]);
    b.load(s, slots[s]);
  }
  a.reg(true, CORR_CONTROL, CORR_CONTROL_ARM);
  b.reg(true, CORR_CONTROL, CORR_CONTROL_ARM);
  sc_core::sc_start(clocks(53 * 80));  // the last band ends on row 33: its results are in
  const auto expected = correlator::correlate(view(image), slots);
  for (unsigned s = 0; s < slots.size(); ++s) {
    EXPECT_EQ(a.result(s), expected[s]) << s;
    EXPECT_EQ(b.result(s), expected[s]) << s;
    EXPECT_EQ(a.reg(false, CORR_SLOT(s) + CORR_SLOT_CORE), s % 2) << s;
  }
  EXPECT_EQ(a.reg(false, CORR_ACTIVE), 5u);
  EXPECT_EQ(a.reg(false, CORR_STATUS) & CORR_STATUS_UNSCHEDULED, 0u);

  const correlator::Slot tall = slot_at(image, 0, 0, 10, 30, 5, 5);
  a.load(5, tall);
  a.reg(true, CORR_CONTROL, CORR_CONTROL_ARM);  // for frame 1
  sc_core::sc_start(clocks(2 * 80 * 56) - sc_core::sc_time_stamp());
  EXPECT_EQ(a.reg(false, CORR_FRAME_ID), 1u);
  EXPECT_EQ(a.reg(false, CORR_STATUS) & CORR_STATUS_UNSCHEDULED, CORR_STATUS_UNSCHEDULED);
  std::vector<correlator::Slot> all = slots;
  all.push_back(tall);
  const auto expected_all = correlator::correlate(view(image), all);
  int unserved = 0;
  for (unsigned s = 0; s < all.size(); ++s) {
    if (a.reg(false, CORR_SLOT(s) + CORR_SLOT_CORE) == CORR_NO_CORE) {
      ++unserved;
      EXPECT_FALSE(a.result(s).valid) << s;
    } else {
      EXPECT_EQ(a.result(s), expected_all[s]) << s;
    }
  }
  // First fit by first row: slot 0 and the tall window take both cores for
  // rows 6 .. 9, so slot 1 (from row 6) and slot 3 (rows 18 .. 27, while the
  // tall window and slot 2 hold the cores) find none.
  EXPECT_EQ(unserved, 2);
  EXPECT_EQ(a.reg(false, CORR_SLOT(1) + CORR_SLOT_CORE), CORR_NO_CORE);
  EXPECT_EQ(a.reg(false, CORR_SLOT(3) + CORR_SLOT_CORE), CORR_NO_CORE);
  EXPECT_EQ(a.reg(false, CORR_ACTIVE), 4u);
}

TEST(CorrelatorModel, WithoutTheSchedulerTheFirstNEnabledSlotsAreServed) {
  const cv::Mat image = scene_image();
  vp::CorrelatorConfig c;
  c.enabled = true;
  c.n = 2;
  Bench b("b", c, image);
  for (unsigned s = 0; s < 3; ++s)
    b.load(s, slot_at(image, 5 + 10 * static_cast<int>(s), 5, 15 + 10 * static_cast<int>(s), 15, 10,
                      10));
  b.reg(true, CORR_CONTROL, CORR_CONTROL_ARM);
  sc_core::sc_start(clocks(80 * 56));
  EXPECT_TRUE(b.result(0).valid);
  EXPECT_TRUE(b.result(1).valid);
  EXPECT_FALSE(b.result(2).valid);
  EXPECT_EQ(b.reg(false, CORR_SLOT(2) + CORR_SLOT_CORE), CORR_NO_CORE);
  EXPECT_EQ(b.reg(false, CORR_STATUS) & CORR_STATUS_UNSCHEDULED, CORR_STATUS_UNSCHEDULED);
}

TEST(CorrelatorModel, RegistersFollowTheirTable) {
  test::ServiceSet shared;
  vp::CorrelatorConfig config;
  config.n = 12;
  vp::CorrelatorIp ip("correlator", shared.services, config, small_camera());
  test::RegisterPort cpu(ip);
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  std::map<uint32_t, uint32_t> at_reset{{CORR_CORES, 12}};
  for (unsigned s = 0; s < CORR_MAX_SLOTS; ++s)
    at_reset[CORR_SLOT(s) + CORR_SLOT_CORE] = CORR_NO_CORE;  // no slot served yet
  test::expect_register_table_behaviour(ip, cpu, at_reset);
}
