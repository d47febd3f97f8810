// The VDMA's S2MM channel on its own: registers as PG020 defines them, the
// bytes of each line at start address + line x stride, and the line buffer
// rule worked out by hand against a memory that never answers.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <algorithm>
#include <cstring>
#include <sstream>

#include "model_fixtures.h"
#include "tests/support/csv.h"
#include "tests/support/device_bench.h"
#include "tests/support/image_sources.h"
#include "vp/camera/camera.h"
#include "vp/camera/video_timing.h"
#include "vp/kernel/clock.h"
#include "vp/periph/vdma/regs.h"
#include "vp/periph/vdma/vdma.h"

namespace {

// A small camera: 64 x 8 active in 80 x 10 clocks; pixel (x, y) of frame n = x + 3y + 7n.

vp::CameraConfig small_camera() {
  return test::small_camera(64, 8, 80, 10, vp::CameraConfig{}.pclk_hz);
}

// The register side: an initiator module for the AXI4-Lite accesses.
struct RegisterMaster : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<RegisterMaster> socket{"socket"};
  explicit RegisterMaster(sc_core::sc_module_name n) : sc_module(n) {}
};

struct Bench {
  test::CameraRig shared;
  vp::StatsRegistry& stats = shared.stats;
  vp::FrameTable& frames = shared.frames;
  vp::Camera& camera = shared.camera;
  vp::VdmaConfig config;
  vp::Vdma vdma;
  test::AtMemory memory{"memory"};
  RegisterMaster cpu{"cpu"};
  int interrupts = 0;

  explicit Bench(vp::VdmaConfig c, const vp::CameraConfig& camera_config = small_camera(),
                 bool depth_stream = false)
      : shared("camera", camera_config, std::make_unique<test::RampSource>(64, 8)),
        config(c),
        vdma("vdma", shared.services, config, 8) {
    if (depth_stream)
      camera.subscribe_depth(vdma);
    else
      camera.subscribe(vdma);
    vdma.master.socket.bind(memory.socket);
    cpu.socket.bind(vdma.socket);
    vdma.irq.connect([this] { ++interrupts; });
  }
  uint32_t access(bool write, uint32_t offset, uint32_t value = 0) {
    tlm::tlm_generic_payload gp;
    gp.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    gp.set_address(offset);
    gp.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    gp.set_data_length(4);
    gp.set_streaming_width(4);
    sc_core::sc_time delay;
    cpu.socket->b_transport(gp, delay);
    EXPECT_TRUE(gp.is_response_ok()) << "register " << offset;
    return value;
  }
  void start(uint32_t cr_extra, uint32_t hsize = 64, uint32_t vsize = 8, uint32_t stride = 100) {
    access(true, VDMA_S2MM_FRMSTORE, 2);
    access(true, VDMA_S2MM_START_ADDRESS(0), 0x1000);
    access(true, VDMA_S2MM_START_ADDRESS(1), 0x3000);
    access(true, VDMA_S2MM_CR, VDMA_CR_RS | cr_extra);
    access(true, VDMA_S2MM_HSIZE, hsize);
    access(true, VDMA_S2MM_FRMDLY_STRIDE, stride);
    access(true, VDMA_S2MM_VSIZE, vsize);
  }
};

vp::VdmaConfig vdma_config(uint64_t line_buffer, uint64_t outstanding, uint64_t beats) {
  vp::VdmaConfig c;
  c.enabled = true;
  c.line_buffer = vp::ByteSize{line_buffer};
  c.outstanding = outstanding;
  c.max_burst_beats = beats;
  return c;
}

}  // namespace

TEST(VdmaModel, WritesEachLineAtItsStrideAndCyclesTheBuffers) {
  Bench b(vdma_config(4096, 8, 16));
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & VDMA_SR_HALTED, VDMA_SR_HALTED);
  EXPECT_EQ(b.access(false, VDMA_VERSION), VDMA_VERSION_VALUE);
  b.start(VDMA_CR_CIRCULAR | VDMA_CR_FRMCNT_IRQ_EN | (1u << VDMA_CR_IRQ_FRAME_COUNT_SHIFT));
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & VDMA_SR_HALTED, 0u);
  // Two frames: 2 x 800 clocks of 39.7 ns after the 1 us start.
  sc_core::sc_start(sc_core::sc_time(66, sc_core::SC_US));
  EXPECT_EQ(b.vdma.frames_written(), 2u);
  EXPECT_EQ(b.interrupts, 2);
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & VDMA_SR_FRMCNT_IRQ, VDMA_SR_FRMCNT_IRQ);
  b.access(true, VDMA_S2MM_SR, VDMA_SR_FRMCNT_IRQ);  // write 1 to clear
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & VDMA_SR_FRMCNT_IRQ, 0u);
  for (int frame = 0; frame < 2; ++frame) {
    const uint32_t base = frame == 0 ? 0x1000 : 0x3000;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 64; ++x)
        ASSERT_EQ(b.memory.bytes[base + 100 * y + x], static_cast<uint8_t>(x + 3 * y + 7 * frame))
            << frame << " " << x << "," << y;
    EXPECT_EQ(b.memory.bytes[base + 100 * 0 + 64], 0);  // stride padding untouched
  }
  // One burst per line: 64 bytes in 16 beats of 8 would allow 128.
  EXPECT_EQ(b.memory.writes, 16u);
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & 0xFF0u, 0u);  // no errors
}

TEST(VdmaModel, TheDepthStreamLandsAsSixteenBitPixelsAndZerosWithoutDepth) {
  // On the camera's depth stream HSIZE is 2 bytes per pixel: each line's
  // 128 bytes are the source's depth, little-endian, in one 128-byte burst
  // ready at the line's last pixel; a frame without depth (the source's odd
  // frames) lands as zeros (no measurement).
  Bench b(vdma_config(4096, 8, 16), small_camera(), true);
  b.start(VDMA_CR_CIRCULAR, 128, 8, 160);
  sc_core::sc_start(sc_core::sc_time(66, sc_core::SC_US));
  ASSERT_EQ(b.vdma.frames_written(), 2u);
  for (int frame = 0; frame < 2; ++frame) {
    const uint32_t base = frame == 0 ? 0x1000 : 0x3000;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 64; ++x) {
        const uint16_t want = frame == 0 ? test::RampSource::depth(x, y, 0) : 0;
        const uint16_t got = static_cast<uint16_t>(b.memory.bytes[base + 160 * y + 2 * x] |
                                                   b.memory.bytes[base + 160 * y + 2 * x + 1] << 8);
        ASSERT_EQ(got, want) << frame << " " << x << "," << y;
      }
  }
  EXPECT_EQ(b.memory.writes, 16u);  // a 128-byte burst per line
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & 0xFF0u, 0u);
}

TEST(VdmaModel, ALineThatFindsTheLineBufferFullIsDropped) {
  // Bursts of one line (64 B), two in flight, a 128-byte line buffer, a memory
  // that never answers: lines 0 and 1 go out and stay in flight; lines 2 and
  // 3 wait in the line buffer (64 + 64 = 128 B: full); lines 4..7 find no room.
  Bench b(vdma_config(128, 2, 8));
  b.memory.answer = false;
  b.start(VDMA_CR_CIRCULAR | VDMA_CR_ERR_IRQ_EN);
  sc_core::sc_start(sc_core::sc_time(32, sc_core::SC_US));  // frame 0 only (frame 1 at 32.78 us)
  EXPECT_EQ(b.stats.to_json()["vdma"]["dropped_lines"], 4);
  EXPECT_EQ(b.memory.writes, 2u);
  const uint32_t sr = b.access(false, VDMA_S2MM_SR);
  EXPECT_EQ(sr & VDMA_SR_INT_ERR, VDMA_SR_INT_ERR);
  EXPECT_EQ(sr & VDMA_SR_ERR_IRQ, VDMA_SR_ERR_IRQ);
  EXPECT_GE(b.interrupts, 1);
  EXPECT_EQ(b.vdma.frames_written(), 0u);  // its writes never completed
}

TEST(VdmaModel, GeometryMismatchesSetTheSofAndEolErrors) {
  vp::VdmaConfig c = vdma_config(4096, 8, 16);
  c.stop_on_geometry_error = false;  // the hardware's behaviour only
  Bench b(c);
  // VSIZE 6 of the camera's 8 lines (a frame too long: SOFLateErr), HSIZE 80
  // of its 64 pixels (a line too short: EOLEarlyErr).
  b.start(VDMA_CR_CIRCULAR, 80, 6);
  sc_core::sc_start(sc_core::sc_time(32, sc_core::SC_US));
  const uint32_t sr = b.access(false, VDMA_S2MM_SR);
  EXPECT_EQ(sr & VDMA_SR_SOF_LATE, VDMA_SR_SOF_LATE);
  EXPECT_EQ(sr & VDMA_SR_EOL_EARLY, VDMA_SR_EOL_EARLY);
  EXPECT_EQ(b.interrupts, 0);              // error interrupts not enabled
  EXPECT_EQ(b.vdma.frames_written(), 1u);  // six lines of 64 bytes written
  EXPECT_EQ(b.memory.bytes[0x1000 + 100 * 5], static_cast<uint8_t>(15));
  EXPECT_EQ(b.memory.bytes[0x1000 + 100 * 6], 0);
  // Halt: RS cleared, nothing in flight.
  b.access(true, VDMA_S2MM_CR, 0);
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & VDMA_SR_HALTED, VDMA_SR_HALTED);
  // Reset: registers to their defaults.
  b.access(true, VDMA_S2MM_CR, VDMA_CR_RESET);
  EXPECT_EQ(b.access(false, VDMA_S2MM_HSIZE), 0u);
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & 0xFFF0u, 0u);
}

// A line longer than HSIZE (EOLLateErr): only its first HSIZE bytes are
// stored, each line at its stride; the rest of the line goes nowhere.
TEST(VdmaModel, ALineLongerThanHsizeStoresHsizeBytesOfIt) {
  vp::VdmaConfig c = vdma_config(4096, 8, 16);
  c.stop_on_geometry_error = false;
  Bench b(c);
  b.start(VDMA_CR_CIRCULAR, 40, 8);  // 40 of the camera's 64 pixels a line
  sc_core::sc_start(sc_core::sc_time(32, sc_core::SC_US));
  EXPECT_EQ(b.access(false, VDMA_S2MM_SR) & VDMA_SR_EOL_LATE, VDMA_SR_EOL_LATE);
  for (int y = 0; y < 8; ++y) {
    SCOPED_TRACE(y);
    const size_t line = 0x1000 + 100 * static_cast<size_t>(y);
    EXPECT_EQ(b.memory.bytes[line + 0], static_cast<uint8_t>(3 * y));
    EXPECT_EQ(b.memory.bytes[line + 39], static_cast<uint8_t>(39 + 3 * y));
    for (size_t x = 40; x < 100; ++x) EXPECT_EQ(b.memory.bytes[line + x], 0) << "x " << x;
  }
}

// With stop_on_geometry_error (the default) a mismatch ends the run: the
// error names the VDMA, the frame and both sizes, after VDMASR has the bit.
static std::string run_until_geometry_error(uint32_t hsize, uint32_t vsize, uint32_t cr_extra = 0) {
  Bench b(vdma_config(4096, 8, 16));
  b.start(VDMA_CR_CIRCULAR | cr_extra, hsize, vsize);
  try {
    sc_core::sc_start(sc_core::sc_time(40, sc_core::SC_US));
  } catch (const sc_core::sc_report& r) {
    EXPECT_TRUE(b.access(false, VDMA_S2MM_SR) & VDMA_SR_ERROR_BITS);
    if (cr_extra & VDMA_CR_ERR_IRQ_EN) {
      EXPECT_EQ(b.interrupts, 1);
    }
    return r.what();
  }
  return "no error";
}

TEST(VdmaModel, ALineLongerThanHsizeEndsTheRunNamingBothSizes) {
  const std::string e = run_until_geometry_error(48, 8, VDMA_CR_ERR_IRQ_EN);
  EXPECT_NE(e.find("vdma: frame 0: line 0 has 64 pixels, HSIZE is 48 bytes (EOL late)"),
            std::string::npos)
      << e;
}

TEST(VdmaModel, ALineShorterThanHsizeEndsTheRunNamingBothSizes) {
  const std::string e = run_until_geometry_error(80, 8);
  EXPECT_NE(e.find("line 0 has 64 pixels, HSIZE is 80 bytes (EOL early)"), std::string::npos) << e;
}

TEST(VdmaModel, AFrameShorterThanVsizeEndsTheRunNamingBothSizes) {
  const std::string e = run_until_geometry_error(64, 10);
  EXPECT_NE(e.find("vdma: frame 0: the camera's frame has 8 lines, VSIZE is 10 (SOF early)"),
            std::string::npos)
      << e;
}

TEST(VdmaModel, AFrameLongerThanVsizeEndsTheRunNamingBothSizes) {
  const std::string e = run_until_geometry_error(64, 6);
  EXPECT_NE(e.find("the camera's frame has 8 lines, VSIZE is 6 (SOF late)"), std::string::npos)
      << e;
}

TEST(VdmaModel, ParkModeWritesEveryFrameIntoTheParkedBuffer) {
  Bench b(vdma_config(4096, 8, 16));
  b.access(true, VDMA_PARK_PTR, 1u << VDMA_PARK_WR_REF_SHIFT);
  b.start(0);  // Circular_Park = 0: park
  sc_core::sc_start(sc_core::sc_time(66, sc_core::SC_US));
  EXPECT_EQ(b.vdma.frames_written(), 2u);
  EXPECT_EQ(b.vdma.buffer_of(0), 0x3000u);
  EXPECT_EQ(b.vdma.buffer_of(1), 0x3000u);
  EXPECT_EQ(b.access(false, VDMA_PARK_PTR) >> VDMA_PARK_WR_STORE_SHIFT & 0x1Fu, 1u);
  EXPECT_EQ(b.memory.bytes[0x3000 + 100 * 7 + 63], static_cast<uint8_t>(63 + 21 + 7));  // frame 1
  EXPECT_EQ(b.memory.bytes[0x1000], 0);  // buffer 0 untouched
}

TEST(Vdma, RegistersFollowTheirTable) {
  test::EngineBench<vp::Vdma, vp::VdmaConfig> b(vp::VdmaConfig{}, "vdma");
  // Halted, and one frame to the next frame-count interrupt (IRQFrameCount 0 acts as 1).
  const uint32_t halted = VDMA_SR_HALTED | (1u << VDMA_SR_IRQ_FRAME_COUNT_SHIFT);
  test::expect_register_table_behaviour(b.engine, b.cpu,
                                        {{VDMA_S2MM_SR, halted}, {VDMA_MM2S_SR, halted}});
}

TEST(VdmaModel, AFrameIsInDdrWhenItsLastBurstsWriteIsAnswered) {
  // frames.csv t_vdma_ns of frame 0, derived by hand: one 64-byte burst per
  // line (a 16-beat burst would hold 128 bytes), the last one ready one pixel
  // clock after the frame's last pixel, issued at once (nothing in flight),
  // answered by the test memory 10 ns after its BEGIN_REQ. The camera's pixel
  // clock starts at camera.start.
  Bench b(vdma_config(4096, 8, 16));
  b.start(VDMA_CR_CIRCULAR);
  sc_core::sc_start(sc_core::sc_time(40, sc_core::SC_US));
  const vp::CameraConfig cam = small_camera();
  const vp::VideoTiming timing = vp::VideoTiming::from(cam);
  const vp::ClockDomain pclk("pclk", cam.pclk_hz);
  const sc_core::sc_time ready = pclk.edge(timing.pixel_edge(0, cam.height - 1, cam.width - 1) + 1);
  const double expected_ns =
      (vp::ps_time(cam.start.ps) + ready + sc_core::sc_time(10, sc_core::SC_NS)).to_seconds() * 1e9;
  EXPECT_NEAR(std::stod(test::csv_cell(b.frames.csv(), 0, "t_vdma_ns")), expected_ns, 0.0005);
}

TEST(VdmaModel, StallIsTheTimeReadyBurstsWaitForTheBus) {
  // vdma.stall_ns derived by hand: a 1 GHz pixel clock, bursts of one 8-byte
  // beat (ready every 8 pixel clocks, 1 clock after their last pixel), one
  // write in flight, answered by the test memory 10 ns after its BEGIN_REQ.
  // In a line burst k is ready at r0 + 8k ns but can go only at r0 + 10k
  // ns: it waits 2k ns, 2 x (0 + 1 + ... + 7) = 56 ns per line; the 16
  // blanking clocks let the last one's answer (r0 + 80) come before the next
  // line's first burst is ready (r0 + 80 as well: no wait).
  const vp::CameraConfig cam = test::small_camera(64, 8, 80, 10, vp::Frequency{1000000000});
  Bench b(vdma_config(4096, 1, 1), cam);
  b.start(VDMA_CR_CIRCULAR);
  const uint64_t frames = 3;
  const vp::VideoTiming timing = vp::VideoTiming::from(cam);
  sc_core::sc_start(
      vp::ps_time(cam.start.ps) +
      sc_core::sc_time(static_cast<double>(frames * timing.frame_clocks), sc_core::SC_NS));
  const uint64_t beats_per_line = cam.width / 8;
  uint64_t per_line_ns = 0;
  for (uint64_t k = 0; k < beats_per_line; ++k) per_line_ns += (10 - 8) * k;
  ASSERT_EQ(per_line_ns, 56u);
  const nlohmann::json m = b.stats.to_json();
  EXPECT_NEAR(m["vdma"]["stall_ns"].get<double>(),
              static_cast<double>(frames * cam.height * per_line_ns), 1e-6);
  EXPECT_EQ(m["vdma"]["frames"], frames);
  // The backlog when the writer takes burst k (at r0 + 10(k - 1), as burst
  // k - 1 is accepted): burst k + 1, ready at r0 + 8(k + 1), never is yet
  // (k < 9), so the largest backlog is the one burst.
  EXPECT_EQ(m["vdma"]["max_line_buffer_bytes"].get<uint64_t>(), 8u);
}
