// The VDMA's read channel (MM2S) on its own: a stored frame out as a video
// stream at the PL clock, its times worked out by hand from the clock, the
// video timing, the line buffer and a memory answering every read 10 ns
// after its request (model_fixtures.h AtMemory).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model_fixtures.h"
#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/periph/vdma/regs.h"
#include "vp/periph/vdma/vdma.h"

namespace {

// Frames of 64 x 8 active pixels; frame n of the store at 0x1000 (n + 1),
// pixel (x, y) of it = x + 3y + 11n.
constexpr uint32_t kWidth = 64, kHeight = 8, kStride = 100;
uint32_t frame_address(uint64_t n) {
  return static_cast<uint32_t>(0x1000 * (n + 1));
}
uint8_t pixel(uint32_t x, uint32_t y, uint64_t n) {
  return static_cast<uint8_t>(x + 3 * y + 11 * n);
}

struct Beat {
  uint64_t frame;
  uint32_t line;
  sc_core::sc_time first, last;  // pixel times of pixels 0 and width - 1
  std::vector<uint8_t> pixels;
  bool start_of_frame;
};

struct Recorder : vp::VideoSink {
  std::vector<Beat> beats;
  void on_video(const vp::VideoBeat& b) override {
    EXPECT_EQ(sc_core::sc_time_stamp(), b.pixel_time(0));  // delivered at its first pixel
    beats.push_back({b.frame, b.line, b.pixel_time(0), b.pixel_time(b.count - 1),
                     std::vector<uint8_t>(b.pixels, b.pixels + b.count), b.start_of_frame});
  }
};

struct Bench {
  test::ServiceSet shared;
  vp::Mm2sVideo video;
  std::vector<std::pair<uint64_t, sc_core::sc_time>> starts, ends;
  std::vector<sc_core::sc_time> interrupts;
  Recorder sink;
  vp::Vdma vdma;
  test::AtMemory memory{"memory"};
  test::RegisterPort cpu{vdma};

  static vp::VdmaConfig config(uint64_t line_buffer) {
    vp::VdmaConfig c;
    c.enabled = true;
    c.line_buffer = vp::ByteSize{line_buffer};
    return c;  // 16-beat bursts of 8 bytes, 8 outstanding
  }
  Bench(uint32_t h_total, uint64_t pixel_clock_hz, uint64_t line_buffer)
      : video(make_video(h_total, pixel_clock_hz)),
        vdma("vdma", shared.services, config(line_buffer), 8, &video) {
    vdma.subscribe_mm2s(sink);
    vdma.master.socket.bind(memory.socket);
    vdma.irq_mm2s.connect([this] { interrupts.push_back(sc_core::sc_time_stamp()); });
    for (uint64_t n = 0; n < 3; ++n)
      for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x)
          memory.bytes[frame_address(n) + kStride * y + x] = pixel(x, y, n);
  }
  vp::Mm2sVideo make_video(uint32_t h_total, uint64_t hz) {
    vp::Mm2sVideo v;
    v.width = kWidth;
    v.height = kHeight;
    v.h_total = h_total;
    v.v_total = 10;
    v.pixel_clock = vp::Frequency{hz};
    v.frame_of = [](uint32_t address) -> std::optional<uint64_t> {
      if (address < 0x1000 || address % 0x1000 != 0 || address > frame_address(2))
        return std::nullopt;
      return address / 0x1000 - 1;
    };
    v.on_start = [this](uint64_t f, const sc_core::sc_time& t) { starts.push_back({f, t}); };
    v.on_end = [this](uint64_t f, const sc_core::sc_time& t) { ends.push_back({f, t}); };
    return v;
  }
  // Frames `count` from buffer 0 (circular through `buffers`), FrameCntEn:
  // the channel halts after them.
  void send(std::vector<uint32_t> buffers, uint32_t count, uint32_t hsize = kWidth) {
    cpu.write(VDMA_MM2S_FRMSTORE, static_cast<uint32_t>(buffers.size()));
    for (size_t i = 0; i < buffers.size(); ++i)
      cpu.write(VDMA_MM2S_START_ADDRESS(static_cast<uint32_t>(i)), buffers[i]);
    cpu.write(VDMA_MM2S_CR, VDMA_CR_RS | VDMA_CR_CIRCULAR | VDMA_CR_FRAMECNT_EN |
                                VDMA_CR_FRMCNT_IRQ_EN | (count << VDMA_CR_IRQ_FRAME_COUNT_SHIFT));
    cpu.write(VDMA_MM2S_HSIZE, hsize);
    cpu.write(VDMA_MM2S_FRMDLY_STRIDE, kStride);
    cpu.write(VDMA_MM2S_VSIZE, kHeight);
  }
};

sc_core::sc_time ns(double v) {
  return sc_core::sc_time(v, sc_core::SC_NS);
}

std::string run_until_error(double until_us = 50) {
  try {
    sc_core::sc_start(sc_core::sc_time(until_us, sc_core::SC_US));
  } catch (const sc_core::sc_report& r) {
    return r.what();
  }
  return "no error";
}

}  // namespace

TEST(VdmaMm2s, SendsTheStoredFrameAtThePlClockWithTheVideoTiming) {
  // 80 MHz: 12.5 ns a clock, 80 clocks a line. Line 0's read (a 64-byte
  // burst, a 4 KiB line buffer) goes out at 0 and is answered at 10 ns, so
  // the frame starts at the first edge after: edge 1,
  // 12.5 ns; line y at edge 1 + 80y; its last pixel out at edge
  // 1 + 7 * 80 + 64 = 625, 7812.5 ns: the end, the interrupt.
  Bench b(80, 80'000'000, 4096);
  EXPECT_TRUE(b.cpu.read(VDMA_MM2S_SR) & VDMA_SR_HALTED);
  b.send({frame_address(1)}, 1);
  EXPECT_FALSE(b.cpu.read(VDMA_MM2S_SR) & VDMA_SR_HALTED);
  sc_core::sc_start(sc_core::sc_time(20, sc_core::SC_US));
  ASSERT_EQ(b.sink.beats.size(), kHeight);
  for (uint32_t y = 0; y < kHeight; ++y) {
    const Beat& beat = b.sink.beats[y];
    EXPECT_EQ(beat.frame, 1u);  // the store's frame at that address
    EXPECT_EQ(beat.line, y);
    EXPECT_EQ(beat.start_of_frame, y == 0);
    EXPECT_EQ(beat.first, ns(12.5 + 1000.0 * y)) << y;
    EXPECT_EQ(beat.last, ns(12.5 + 1000.0 * y + 63 * 12.5)) << y;
    for (uint32_t x = 0; x < kWidth; ++x)
      ASSERT_EQ(beat.pixels[x], pixel(x, y, 1)) << x << "," << y;
  }
  ASSERT_EQ(b.starts.size(), 1u);
  EXPECT_EQ(b.starts[0].first, 1u);
  EXPECT_EQ(b.starts[0].second, ns(12.5));
  ASSERT_EQ(b.ends.size(), 1u);
  EXPECT_EQ(b.ends[0].second, ns(7812.5));
  ASSERT_EQ(b.interrupts.size(), 1u);
  EXPECT_EQ(b.interrupts[0], ns(7812.5));
  // FrameCntEn with IRQFrameCount 1: halted after the frame, RS cleared.
  const uint32_t sr = b.cpu.read(VDMA_MM2S_SR);
  EXPECT_TRUE(sr & VDMA_SR_HALTED);
  EXPECT_TRUE(sr & VDMA_SR_FRMCNT_IRQ);
  EXPECT_EQ(sr & VDMA_SR_ERROR_BITS, 0u);
  EXPECT_EQ(b.cpu.read(VDMA_MM2S_CR) & VDMA_CR_RS, 0u);
  // The least margin of lines 1..7 (line 0 sets the start): the memory takes
  // the next request with its answer to the last, so line y is whole at
  // 10 (y + 1) ns; line 1 at 20 ns, out at 1012.5 ns.
  EXPECT_DOUBLE_EQ(b.shared.stats.to_json()["vdma"]["mm2s_min_lead_ns"].get<double>(), 992.5);
  EXPECT_EQ(b.shared.stats.to_json()["vdma"]["mm2s_frames"].get<uint64_t>(), 1u);
}

TEST(VdmaMm2s, BackToBackFramesAreAFramePeriodApartAndTheChannelRestarts) {
  // Two frames circular through buffers of frames 0 and 2: the second is
  // read as soon as the line buffer has room, but starts one frame period
  // (80 x 10 clocks) after the first: edge 801, 10012.5 ns. Sent again from
  // halted, frame 1 starts at the first edge once its first line is in.
  Bench b(80, 80'000'000, 4096);
  b.send({frame_address(0), frame_address(2)}, 2);
  sc_core::sc_start(sc_core::sc_time(30, sc_core::SC_US));
  ASSERT_EQ(b.starts.size(), 2u);
  EXPECT_EQ(b.starts[0], std::make_pair(uint64_t{0}, ns(12.5)));
  EXPECT_EQ(b.starts[1], std::make_pair(uint64_t{2}, ns(10012.5)));
  ASSERT_EQ(b.sink.beats.size(), 2 * kHeight);
  EXPECT_EQ(b.sink.beats[kHeight + 7].pixels[5], pixel(5, 7, 2));
  ASSERT_EQ(b.interrupts.size(), 1u);  // IRQFrameCount 2: one interrupt, after both
  EXPECT_EQ(b.interrupts[0], ns(10012.5 + 7 * 1000 + 64 * 12.5));
  EXPECT_TRUE(b.cpu.read(VDMA_MM2S_SR) & VDMA_SR_HALTED);

  // At 30 us: reads answered at 30.010 us, the next edge is 30.0125 us.
  b.send({frame_address(1)}, 1);
  sc_core::sc_start(sc_core::sc_time(20, sc_core::SC_US));
  ASSERT_EQ(b.starts.size(), 3u);
  EXPECT_EQ(b.starts[2], std::make_pair(uint64_t{1}, ns(30012.5)));
}

// 200 MHz (5 ns), 65 clocks a line. Line 0 is whole at 10 ns, edge 2: the
// frame starts there. With room for one 64-byte line, line 1 is read only
// when line 0's last pixel has gone out (edge 2 + 64 = 66, 330 ns) and is
// whole at 340 ns, after its first pixel at edge 67 (335 ns): an underflow.
// With two lines of room, line 1 is read right after line 0 and line k + 2
// as line k ends.
TEST(VdmaMm2s, ALineBufferOfTwoLinesKeepsUpWithAFastVideoClock) {
  Bench b(65, 200'000'000, 128);
  b.send({frame_address(0)}, 1);
  EXPECT_EQ(run_until_error(), "no error");
  EXPECT_EQ(b.ends.size(), 1u);
  EXPECT_EQ(b.starts.at(0).second, ns(10));  // whole at 10 ns, edge 2 exactly
  // Line 1 whole at 20 ns (the memory takes one request at a time), out at
  // 335 ns: 315 ns ahead, the least margin; line k + 2 whole 10 ns after line
  // k's end (edge 66 + 65k), out 66 clocks after it: 320 ns ahead.
  EXPECT_DOUBLE_EQ(b.shared.stats.to_json()["vdma"]["mm2s_min_lead_ns"].get<double>(), 315.0);
}

TEST(VdmaMm2s, ALineBufferOfOneLineUnderflowsAndTheRunEndsNamingTheLine) {
  Bench b(65, 200'000'000, 64);
  b.send({frame_address(0)}, 1);
  const std::string e = run_until_error();
  EXPECT_NE(e.find("vdma: MM2S underflow: frame 0 line 1 was not whole in the 64-byte line "
                   "buffer at its first pixel's time 335 ns"),
            std::string::npos)
      << e;
}

TEST(VdmaMm2s, AFrameSizeTheVideoOutputDoesNotSendEndsTheRunNamingBoth) {
  Bench b(80, 80'000'000, 4096);
  b.send({frame_address(0)}, 1, 48);
  const std::string e = run_until_error();
  EXPECT_NE(e.find("vdma: MM2S: HSIZE is 48 bytes, a line is 64 pixels of 1 byte"),
            std::string::npos)
      << e;
  EXPECT_TRUE(b.sink.beats.empty());
}

TEST(VdmaMm2s, ABufferThatIsNotAStoredFrameEndsTheRunNamingItsAddress) {
  Bench b(80, 80'000'000, 4096);
  b.send({0x1800}, 1);
  const std::string e = run_until_error();
  EXPECT_NE(e.find("vdma: MM2S: frame buffer 0x00001800 is not a frame of the frame store"),
            std::string::npos)
      << e;
}
