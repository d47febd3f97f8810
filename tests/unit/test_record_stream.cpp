// The record stream's rules (vp/periph/record_stream.h) at their source, on
// a record of its own and a FIFO that nothing drains until the test pops it:
// a frame starts only with room for a record, its end record and the end
// records still waiting; the limit drops, a FIFO without room for the end
// record loses, each at its boundary; OVERFLOW once a frame; the list's
// time is its last record's in memory. The extractors' model tests check
// the same rules through their registers.
// sc_spawn (the driver thread) needs the dynamic-process API.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "tests/support/csv.h"
#include "tests/support/services.h"
#include "vp/periph/record_stream.h"

namespace {

struct Rec {
  uint32_t value;
  uint32_t end;  // the end record: the frame's counts
};

class Bench : public sc_core::sc_module {
 public:
  using Stream = vp::RecordStream<Rec>;
  test::ServiceSet shared;
  vp::StreamFifo fifo;
  vp::ClockDomain pclk{"pclk", vp::Frequency{100000000}};  // 10 ns
  int overflows = 0, frames_done = 0;
  std::vector<Stream::Frame> entered, in_memory;
  std::vector<sc_core::sc_time> list_times;
  Stream stream;

  Bench(sc_core::sc_module_name name, size_t fifo_bytes)
      : sc_module(name),
        fifo(fifo_bytes),
        stream("records", "ip", shared.services, fifo, 100, 0,
               {"records", "per_frame", "in_memory_ms", "max_fifo_bytes", "t_list_ns", "records"},
               nullptr, hooks()) {}

  vp::VideoBeat start_of(uint64_t frame, uint64_t first_edge) const {
    vp::VideoBeat b;
    b.frame = frame;
    b.start_of_frame = true;
    b.pixel_clock = &pclk;
    b.first_edge = first_edge;
    return b;
  }
  sc_core::sc_time at_ns(double ns) const { return sc_core::sc_time(ns, sc_core::SC_NS); }
  // Everything in the FIFO into memory at the present time.
  void drain() {
    std::vector<uint8_t> bytes(fifo.size());
    bool last = false;
    while (!fifo.empty()) fifo.pop(bytes.data(), bytes.size(), &last);
    fifo.on_delivered(fifo.popped_total(), sc_core::sc_time_stamp());
  }

 private:
  Stream::Hooks hooks() {
    Stream::Hooks h;
    h.raise = [this](vp::RecordEvent e) {
      (e == vp::RecordEvent::Overflow ? overflows : frames_done)++;
    };
    h.seal_end = [](Rec& r, const Stream::Frame& f) { r.value = f.sent; };
    h.frame_entered = [this](const Stream::Frame& f) { entered.push_back(f); };
    h.list_in_memory = [this](const Stream::Frame& f, const sc_core::sc_time& at) {
      in_memory.push_back(f);
      list_times.push_back(at);
    };
    return h;
  }
};

// Runs `body` in a thread of its own, to the end of the simulation.
void run(const std::function<void()>& body) {
  sc_core::sc_spawn_options o;
  sc_core::sc_spawn(body, "driver", &o);
  sc_core::sc_start();
}

}  // namespace

TEST(RecordStream, AFrameStartsOnlyWithRoomForARecordAndEveryEndRecordStillWaiting) {
  // Frame 0's end record waits to enter at 100 ns when frames 1 and 2 start.
  // A start needs (2 + ends waiting) x 8 bytes: 24 with frame 0's end; after
  // frame 1's own end is waiting too, 32. A FIFO of 24 bytes starts frame 1
  // and skips frame 2.
  Bench bench("bench", 24);
  std::vector<bool> started;
  run([&] {
    ASSERT_NE(bench.stream.begin_frame(bench.start_of(0, 0), 10), nullptr);
    bench.stream.emit_end(bench.at_ns(100), {0, 1});
    started.push_back(bench.stream.begin_frame(bench.start_of(1, 1), 10) != nullptr);
    bench.stream.emit_end(bench.at_ns(110), {0, 1});
    started.push_back(bench.stream.begin_frame(bench.start_of(2, 2), 10) != nullptr);
    EXPECT_TRUE(bench.stream.skipped());
  });
  EXPECT_EQ(started, (std::vector<bool>{true, false}));
  EXPECT_EQ(bench.frames_done, 2);
  EXPECT_EQ(bench.shared.stats.to_json()["ip"]["skipped_frames"], 1);
}

TEST(RecordStream, AFifoOfOneByteLessThanTheRuleAsksSkipsTheFrame) {
  // 23 bytes against the 24 a start needs beside one end record waiting.
  Bench bench("bench", 23);
  bool started = true;
  run([&] {
    bench.stream.begin_frame(bench.start_of(0, 0), 10);
    bench.stream.emit_end(bench.at_ns(100), {0, 1});
    started = bench.stream.begin_frame(bench.start_of(1, 1), 10) != nullptr;
  });
  EXPECT_FALSE(started);
}

TEST(RecordStream, ARecordThatWouldLeaveNoRoomForTheEndRecordIsLost) {
  // 24 bytes: the first record leaves 16 (room for one more and the end),
  // the second 8, so the third is lost; the end record fits.
  Bench bench("bench", 24);
  run([&] {
    bench.stream.begin_frame(bench.start_of(0, 0), 10);
    for (uint32_t i = 0; i < 3; ++i) bench.stream.emit(bench.at_ns(10 + i), {i, 0});
    bench.stream.emit_end(bench.at_ns(20), {0, 1});
  });
  ASSERT_EQ(bench.entered.size(), 1u);
  EXPECT_EQ(bench.entered[0].sent, 2u);
  EXPECT_EQ(bench.entered[0].lost, 1u);
  EXPECT_EQ(bench.entered[0].dropped, 0u);
  EXPECT_EQ(bench.overflows, 1);
  EXPECT_EQ(bench.fifo.size(), 24u);
}

TEST(RecordStream, TheLimitDropsEvenWhenTheFifoIsFullAndOverflowIsRaisedOnce) {
  // At most one record, a FIFO of two: the second and third are beyond the
  // limit (dropped, not lost, though the FIFO has no room either).
  Bench bench("bench", 16);
  run([&] {
    bench.stream.begin_frame(bench.start_of(0, 0), 1);
    for (uint32_t i = 0; i < 3; ++i) bench.stream.emit(bench.at_ns(10 + i), {i, 0});
    bench.stream.emit_end(bench.at_ns(20), {0, 1});
  });
  ASSERT_EQ(bench.entered.size(), 1u);
  EXPECT_EQ(bench.entered[0].sent, 1u);
  EXPECT_EQ(bench.entered[0].dropped, 2u);
  EXPECT_EQ(bench.entered[0].lost, 0u);
  EXPECT_EQ(bench.overflows, 1);
}

TEST(RecordStream, AListIsInMemoryAtItsLastRecordOrWithNoneAtItsEndRecord) {
  // Frame 0: two records in memory at 50 ns, its end record at 80 ns: its
  // list time is 50 ns. Frame 1 has no record: its end record's 200 ns.
  Bench bench("bench", 1024);
  run([&] {
    bench.stream.begin_frame(bench.start_of(0, 0), 10);
    bench.stream.emit(bench.at_ns(10), {7, 0});
    bench.stream.emit(bench.at_ns(20), {8, 0});
    bench.stream.emit_end(bench.at_ns(60), {0, 1});
    sc_core::wait(bench.at_ns(50));
    bench.drain();
    sc_core::wait(bench.at_ns(30));
    bench.drain();
    bench.stream.begin_frame(bench.start_of(1, 10), 10);
    bench.stream.emit_end(bench.at_ns(150), {0, 1});
    sc_core::wait(bench.at_ns(120));
    bench.drain();
  });
  ASSERT_EQ(bench.in_memory.size(), 2u);
  EXPECT_EQ(bench.list_times[0], bench.at_ns(80));
  EXPECT_EQ(bench.list_times[1], bench.at_ns(200));
  const std::string csv = bench.shared.frames.csv();
  EXPECT_EQ(test::csv_cell(csv, 0, "t_list_ns"), "50.000") << csv;
  EXPECT_EQ(test::csv_cell(csv, 0, "records"), "2") << csv;
  EXPECT_EQ(test::csv_cell(csv, 1, "t_list_ns"), "200.000") << csv;
  EXPECT_EQ(test::csv_cell(csv, 1, "records"), "0") << csv;
}
