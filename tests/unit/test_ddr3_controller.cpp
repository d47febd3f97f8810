// The DDR3 controller's throughput bounds, derived from the timing
// parameters: back-to-back row hits keep the data bus busy (one BL8 burst
// every tCCD), and reads and writes taken in turn pay the JEDEC turnarounds
// (RD -> WR: CL + tCCD + 2 - CWL; WR -> RD: CWL + BL/2 + tWTR, from CAS to CAS).
#include <gtest/gtest.h>

#include "model_fixtures.h"
#include "vp/kernel/clock.h"
#include "vp/mem/ddr3_controller.h"

namespace {

using test::ScriptedMaster;

// Differences between successive completion times, in DDR clocks, from the
// `skip`-th on (the first ones include the pipeline filling).
std::vector<uint64_t> gaps_in_clocks(const std::vector<sc_core::sc_time>& done,
                                     const vp::ClockDomain& clock, size_t skip) {
  std::vector<uint64_t> gaps;
  for (size_t i = skip + 1; i < done.size(); ++i) {
    const uint64_t a = clock.edge_at_or_after(done[i - 1]), b = clock.edge_at_or_after(done[i]);
    EXPECT_EQ(clock.edge(b), done[i]) << "completion " << i << " is on a DDR clock edge";
    gaps.push_back(b - a);
  }
  return gaps;
}

}  // namespace

TEST(Ddr3Controller, BackToBackRowHitsKeepTheDataBusBusy) {
  // 200 reads of one BL8 burst each, all in one open row, 8 in flight, all
  // inside the first tREFI (no refresh): after the first, one completes
  // every tCCD = BL/2 clocks, the data bus's own rate.
  vp::DdrConfig config;
  config.size = vp::ByteSize{16 << 20};
  const vp::Ddr3Params& t = config.timing;
  const unsigned burst = static_cast<unsigned>(t.burst_bytes());
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::Ddr3Controller ddr("ddr", config, stats, tracer, vp::Duration::from_us(1));
  ScriptedMaster::Script s{'R', "R", 0, burst, t.row_bytes(), 200, burst, 8};
  ScriptedMaster reader("reader", s, stats, tracer, nullptr);
  reader.port.socket.bind(ddr.socket);
  const vp::ClockDomain clock("ddr", config.clock);
  sc_core::sc_start(clock.cycles(t.t_refi - 1));
  ASSERT_EQ(reader.done_at.size(), 200u);
  ASSERT_EQ(t.burst_length / 2, t.t_ccd);  // BL8: the data bus is the limit
  for (uint64_t gap : gaps_in_clocks(reader.done_at, clock, 1)) EXPECT_EQ(gap, t.t_ccd);
  // The bound in bytes per second: one burst per tCCD is the peak rate.
  const double peak = static_cast<double>(config.width_bits / 8 * config.transfers_per_clock) *
                      static_cast<double>(config.clock.hz);
  // (to the picosecond the clock period is rounded to)
  EXPECT_NEAR(burst / clock.cycles(t.t_ccd).to_seconds(), peak, 1e-6 * peak);
}

namespace {
// One port's reads (binding 0) and writes (binding 1), 60 bursts each,
// saturating, in the two halves of one open row (no hazard), run for the
// first tREFI (no refresh); `queue_depth`: the controller's request queue.
struct ReadWriteStreams {
  vp::DdrConfig config;
  const vp::Ddr3Params& t = config.timing;
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  std::string order;
  std::unique_ptr<vp::Ddr3Controller> ddr;
  std::unique_ptr<ScriptedMaster> reader, writer;
  std::unique_ptr<vp::ClockDomain> clock;
  explicit ReadWriteStreams(uint64_t queue_depth) {
    config.size = vp::ByteSize{16 << 20};
    config.queue_depth = queue_depth;
    config.ports = {{"a", 8, 0}};
    const unsigned burst = static_cast<unsigned>(t.burst_bytes());
    const uint64_t half_row = t.row_bytes() / 2;
    ddr = std::make_unique<vp::Ddr3Controller>("ddr", config, stats, tracer,
                                               vp::Duration::from_us(1));
    reader = std::make_unique<ScriptedMaster>(
        "reader", ScriptedMaster::Script{'R', "R", 0, burst, half_row, 60, burst, 8}, stats, tracer,
        &order);
    writer = std::make_unique<ScriptedMaster>(
        "writer", ScriptedMaster::Script{'W', "W", half_row, burst, half_row, 60, burst, 8}, stats,
        tracer, &order);
    reader->port.socket.bind(ddr->socket);
    writer->port.socket.bind(ddr->socket);
    clock = std::make_unique<vp::ClockDomain>("ddr", config.clock);
    sc_core::sc_start(clock->cycles(t.t_refi - 1));
  }
};
}  // namespace

TEST(Ddr3Controller, ReadsAndWritesInTurnPayBothTurnarounds) {
  // One port's reads (binding 0) and writes (binding 1), both saturating, in
  // one open row (different bytes: no hazard). A request queue of one makes
  // the controller take them in turn (the port arbiter alternates), so every
  // read follows a write and every write a read: a read and a write per
  // (CL + tCCD + 2 - CWL) + (CWL + BL/2 + tWTR) clocks.
  ReadWriteStreams streams(1);
  const vp::Ddr3Params& t = streams.t;
  const vp::ClockDomain& clock = *streams.clock;
  const std::string& order = streams.order;
  const ScriptedMaster &reader = *streams.reader, &writer = *streams.writer;
  ASSERT_EQ(order.size(), 120u);
  EXPECT_EQ(order.substr(0, 8), "RWRWRWRW");
  const uint64_t read_to_write = t.cl + t.t_ccd + 2 - t.cwl;
  const uint64_t write_to_read = t.cwl + t.burst_length / 2 + t.t_wtr;
  for (uint64_t gap : gaps_in_clocks(reader.done_at, clock, 2))
    EXPECT_EQ(gap, read_to_write + write_to_read);
  for (uint64_t gap : gaps_in_clocks(writer.done_at, clock, 2))
    EXPECT_EQ(gap, read_to_write + write_to_read);
  // A write's data ends CWL + BL/2 after its CAS; a read's CL + BL/2 after
  // its CAS, read_to_write before the write's CAS.
  const uint64_t r = clock.edge_at_or_after(reader.done_at[10]);
  const uint64_t w = clock.edge_at_or_after(writer.done_at[10]);
  EXPECT_EQ(w - r, read_to_write + t.cwl - t.cl);
}

TEST(Ddr3Controller, TheFrFcfsQueueBatchesReadsAndWritesPastTheAlternation) {
  // The same two streams with the default request queue: the scheduler takes
  // several row hits of one direction before turning, so both streams
  // finish sooner than in turn (the turnarounds are paid per batch).
  ReadWriteStreams streams(vp::DdrConfig{}.queue_depth);
  const vp::Ddr3Params& t = streams.t;
  const vp::ClockDomain& clock = *streams.clock;
  const std::string& order = streams.order;
  const ScriptedMaster &reader = *streams.reader, &writer = *streams.writer;
  ASSERT_EQ(order.size(), 120u);
  const uint64_t in_turn = 60 * (t.cl + t.t_ccd + 2 + t.burst_length / 2 + t.t_wtr);
  const uint64_t last =
      clock.edge_at_or_after(std::max(reader.done_at.back(), writer.done_at.back()));
  EXPECT_LT(last, in_turn);
  EXPECT_NE(order.find("RR"), std::string::npos) << order;
  EXPECT_NE(order.find("WW"), std::string::npos) << order;
}

TEST(Ddr3Controller, QueueWaitIsFromArrivalToTheRequestsFirstDramCommand) {
  // ddr.ports.NAME.queue_wait_ns derived: a read and a write to two rows of
  // bank 0 arrive together at 1 ns. The read's ACT goes on the first DDR
  // edge (c0); the write's PRE must wait for tRAS after that ACT.
  vp::DdrConfig config;
  config.size = vp::ByteSize{16 << 20};
  config.ports = {{"a", 8, 0}};
  const vp::Ddr3Params& t = config.timing;
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::Ddr3Controller ddr("ddr", config, stats, tracer, vp::Duration::from_us(1));
  const sc_core::sc_time arrival(1, sc_core::SC_NS);
  ScriptedMaster::Script read{'R', "R", 0, 0, 0, 1},
      write{'W', "W", t.banks * t.row_bytes(), 0, 0, 1};
  read.start = write.start = arrival;
  ScriptedMaster reader("reader", read, stats, tracer, nullptr);
  ScriptedMaster writer("writer", write, stats, tracer, nullptr);
  reader.port.socket.bind(ddr.socket);
  writer.port.socket.bind(ddr.socket);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
  const vp::ClockDomain clock("ddr", config.clock);
  const uint64_t c0 = clock.edge_at_or_after(arrival);
  const nlohmann::json ports = stats.to_json()["ddr"]["ports"]["a"];
  auto ns = [](const sc_core::sc_time& x) { return x.to_seconds() * 1e9; };
  EXPECT_NEAR(ports["read"]["queue_wait_ns"]["max"].get<double>(), ns(clock.edge(c0) - arrival),
              1e-6);
  EXPECT_NEAR(ports["write"]["queue_wait_ns"]["max"].get<double>(),
              ns(clock.edge(c0 + t.t_ras) - arrival), 1e-6);
  EXPECT_EQ(ports["read"]["transactions"], 1);
  EXPECT_EQ(ports["write"]["bytes"], 32);
}
