// The HOOFR matcher model on its own: its AXI master on a fixed-latency
// memory (an idle bus: nothing else on it), driven through the registers as
// the firmware drives it. The results in memory equal the core's (itself
// equal to a brute force, test_hoofr_match_core.cpp) in one pass and in
// many; a command's time is the README's formula, phase by phase; the lanes
// share the queries; bad tables and bus errors stop a command and say where.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "ip/hoofr_extract/regs.h"
#include "ip/hoofr_match/core.h"
#include "ip/hoofr_match/model.h"
#include "model_fixtures.h"
#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/mem/fixed_latency_memory.h"

namespace {

using hoofr::MatchDescriptor;
using hoofr::MatchTable;

// Where the bench puts the tables (8-byte aligned, as the registers ask).
constexpr uint64_t kQueryIndex = 0x8000, kCandidateIndex = 0x9000;
constexpr uint64_t kQueryTable = 0x10000, kCandidateTable = 0x100000, kResults = 0x200000;

// Random keypoints in cell order: each cell empty, full (10) or in between;
// one in eight repeats the one before (equal distances).
MatchTable random_table(std::mt19937& random, int cells_x, int cells_y) {
  MatchTable t;
  t.cells_x = cells_x;
  t.cells_y = cells_y;
  t.cell_start.push_back(0);
  for (int c = 0; c < cells_x * cells_y; ++c) {
    const auto kind = random() % 4;
    const auto n = kind == 0 ? 0 : kind == 1 ? 10 : random() % 11;
    for (unsigned k = 0; k < n; ++k) {
      MatchDescriptor d;
      for (auto& b : d) b = static_cast<uint8_t>(random());
      if (!t.descriptors.empty() && random() % 8 == 0) d = t.descriptors.back();
      t.descriptors.push_back(d);
      t.cells.push_back(static_cast<uint16_t>(c));
    }
    t.cell_start.push_back(static_cast<uint32_t>(t.descriptors.size()));
  }
  return t;
}

// `per_cell` keypoints in every cell.
MatchTable even_table(std::mt19937& random, int cells_x, int cells_y, int per_cell) {
  MatchTable t;
  t.cells_x = cells_x;
  t.cells_y = cells_y;
  t.cell_start.push_back(0);
  for (int c = 0; c < cells_x * cells_y; ++c) {
    for (int k = 0; k < per_cell; ++k) {
      MatchDescriptor d;
      for (auto& b : d) b = static_cast<uint8_t>(random());
      t.descriptors.push_back(d);
      t.cells.push_back(static_cast<uint16_t>(c));
    }
    t.cell_start.push_back(static_cast<uint32_t>(t.descriptors.size()));
  }
  return t;
}

vp::DdrConfig idle_memory() {
  vp::DdrConfig d;
  d.model = "fixed_latency";
  d.size = vp::ByteSize{4u << 20};
  d.clock = vp::Frequency{500000000};  // 2 ns; 32 bits x 2 transfers: 8 bytes per clock
  return d;                            // read latency 14 clocks, write 13
}

vp::HoofrMatchConfig matcher(uint64_t lanes = 4, uint64_t staging = 65536) {
  vp::HoofrMatchConfig c;
  c.enabled = true;
  c.clock = vp::Frequency{125000000};  // 8 ns: every edge is a memory edge too
  c.lanes = lanes;
  c.staging = vp::ByteSize{staging};
  return c;
}

struct Bench {
  test::ServiceSet shared;
  vp::HoofrMatchIp ip;
  vp::FixedLatencyMemory memory;
  test::RegisterPort cpu;
  std::vector<vp::HoofrMatchIp::Command> commands;
  int interrupts = 0;
  explicit Bench(const vp::HoofrMatchConfig& config = matcher(), const char* name = "matcher")
      : ip(name, shared.services, config, 8),
        memory("memory", idle_memory(), shared.stats, "ddr", shared.tracer,
               vp::Duration::from_us(100)),
        cpu(ip, "cpu") {
    ip.master.socket.bind(memory.socket);
    ip.on_command = [this](const vp::HoofrMatchIp::Command& c) { commands.push_back(c); };
    ip.irq.connect([this] { ++interrupts; });
  }
  // A table's records (x, y, cell, kind and a response around the
  // descriptor, as the extractor writes them) and its 16-bit cell index.
  void put(const MatchTable& t, uint64_t records, uint64_t index) {
    for (size_t k = 0; k < t.descriptors.size(); ++k) {
      hoofr_record r{};
      r.x = static_cast<uint16_t>(k);
      r.y = 7;
      r.cell = t.cells[k];
      r.kind = HOOFR_KIND_KEYPOINT;
      r.u.keypoint.response = static_cast<int64_t>(k) * 1000;
      std::memcpy(r.u.keypoint.descriptor, t.descriptors[k].data(), 32);
      memory.storage().write(records + k * HOOFR_RECORD_BYTES, &r, HOOFR_RECORD_BYTES);
    }
    for (size_t c = 0; c < t.cell_start.size(); ++c) {
      const auto v = static_cast<uint16_t>(t.cell_start[c]);
      memory.storage().write(index + 2 * c, &v, 2);
    }
  }
  void program(const MatchTable& previous, const MatchTable& current) {
    put(previous, kQueryTable, kQueryIndex);
    put(current, kCandidateTable, kCandidateIndex);
    cpu.write(HOOFR_MATCH_GRID, HOOFR_MATCH_GRID_VALUE(previous.cells_x, previous.cells_y));
    cpu.write(HOOFR_MATCH_QUERY_TABLE, static_cast<uint32_t>(kQueryTable));
    cpu.write(HOOFR_MATCH_QUERY_INDEX, static_cast<uint32_t>(kQueryIndex));
    cpu.write(HOOFR_MATCH_QUERY_COUNT, static_cast<uint32_t>(previous.descriptors.size()));
    cpu.write(HOOFR_MATCH_CANDIDATE_TABLE, static_cast<uint32_t>(kCandidateTable));
    cpu.write(HOOFR_MATCH_CANDIDATE_INDEX, static_cast<uint32_t>(kCandidateIndex));
    cpu.write(HOOFR_MATCH_CANDIDATE_COUNT, static_cast<uint32_t>(current.descriptors.size()));
    cpu.write(HOOFR_MATCH_RESULTS, static_cast<uint32_t>(kResults));
  }
  void start(bool run = true) {
    cpu.write(HOOFR_MATCH_CONTROL, HOOFR_MATCH_CONTROL_START | HOOFR_MATCH_CONTROL_IRQ_DONE);
    if (run) sc_core::sc_start(sc_core::sc_time(20, sc_core::SC_MS));
  }
  std::vector<hoofr_match_result> results(size_t queries) {
    std::vector<hoofr_match_result> r(queries);
    memory.storage().read(kResults, r.data(), queries * HOOFR_MATCH_RESULT_BYTES);
    return r;
  }
};

void expect_results_equal_core(const std::vector<hoofr_match_result>& got,
                               const MatchTable& previous, const MatchTable& current,
                               const std::string& what) {
  const auto want = hoofr::match(previous, current);
  ASSERT_EQ(got.size(), want.size());
  for (size_t q = 0; q < want.size(); ++q) {
    ASSERT_EQ(got[q].best_index, want[q].best_index) << what << " query " << q;
    ASSERT_EQ(got[q].best_distance, want[q].best_distance) << what << " query " << q;
    ASSERT_EQ(got[q].second_distance, want[q].second_distance) << what << " query " << q;
    ASSERT_EQ(got[q].candidates, want[q].candidates) << what << " query " << q;
  }
}

uint64_t ceil8(uint64_t bytes) {
  return (bytes + 7) / 8;
}
// The first 8 ns matcher edge at or after t (ps).
uint64_t edge_after(uint64_t t_ps) {
  return (t_ps + 7999) / 8000 * 8000;
}

}  // namespace

TEST(HoofrMatchModel, ResultsInMemoryEqualTheCoreInOnePassAndInMany) {
  // 256 KiB holds both tables whole (about 1,700 keypoints each, 107 KB);
  // 32 KiB (a 24-cell row's queries and candidates at 10 per cell need
  // 30 KiB) makes passes of a few rows, re-reading the rows passes share.
  std::mt19937 random(160);
  struct Case {
    uint64_t staging;
    MatchTable previous, current;
    std::unique_ptr<Bench> bench;
  };
  std::vector<Case> cases;
  for (const uint64_t staging : {262144u, 32768u})
    for (int round = 0; round < 3; ++round) {
      Case c{staging, random_table(random, 24, 14), random_table(random, 24, 14), nullptr};
      c.bench = std::make_unique<Bench>(
          matcher(4, staging),
          ("matcher" + std::to_string(staging) + "_" + std::to_string(round)).c_str());
      cases.push_back(std::move(c));
    }
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  for (Case& c : cases) {
    c.bench->program(c.previous, c.current);
    c.bench->start(false);
  }
  sc_core::sc_start(sc_core::sc_time(20, sc_core::SC_MS));
  for (Case& c : cases) {
    Bench& b = *c.bench;
    ASSERT_EQ(b.commands.size(), 1u);
    EXPECT_EQ(b.commands[0].error, HOOFR_MATCH_ERROR_NONE);
    expect_results_equal_core(b.results(c.previous.descriptors.size()), c.previous, c.current,
                              "staging " + std::to_string(c.staging));
    EXPECT_EQ(b.commands[0].passes > 1, c.staging == 32768) << b.commands[0].passes;
    EXPECT_EQ(b.cpu.read(HOOFR_MATCH_STATUS), HOOFR_MATCH_STATUS_DONE);
    EXPECT_EQ(b.cpu.read(HOOFR_MATCH_IRQ_STATUS), HOOFR_MATCH_IRQ_DONE);
    EXPECT_EQ(b.cpu.read(HOOFR_MATCH_COMPARISONS), b.commands[0].comparisons);
    EXPECT_EQ(b.interrupts, 1);
  }
}

TEST(HoofrMatchModel, ACommandTakesTheReadsTheComparisonsAndTheWritesOfTheFormula) {
  // One pass (24 x 14 cells, random fill, 256 KiB of staging). On the idle memory (2 ns clocks,
  // 8 bytes each, latency 14 reading and 13 writing, eight 128-byte bursts
  // in flight: the data bus never waits for a request) a phase of accesses
  // of B_i bytes started at s ends at the matcher edge at or after
  //   s + (latency + sum ceil(B_i / 8)) x 2 ns,
  // and the comparisons take max over lanes of sum (1 + candidates) + 4 clocks.
  std::mt19937 random(161);
  Bench b(matcher(4, 262144));
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  const MatchTable previous = random_table(random, 24, 14), current = random_table(random, 24, 14);
  b.program(previous, current);
  b.start();
  ASSERT_EQ(b.commands.size(), 1u);
  const vp::HoofrMatchIp::Command& c = b.commands[0];
  const uint64_t queries = previous.descriptors.size(), candidates = current.descriptors.size();
  const uint64_t index_bytes = 2 * (24 * 14 + 1);
  const uint64_t e0 = 0;  // START at 0: the first edge
  const uint64_t e1 = edge_after(e0 + (14 + 2 * ceil8(index_bytes)) * 2000);
  const uint64_t e2 = edge_after(e1 + (14 + ceil8(48 * candidates) + ceil8(48 * queries)) * 2000);
  uint64_t lanes[4] = {};
  const auto results = b.results(queries);
  for (size_t q = 0; q < queries; ++q) lanes[q % 4] += 1 + results[q].candidates;
  const uint64_t compare = *std::max_element(lanes, lanes + 4) + 4;
  const uint64_t e3 = e2 + compare * 8000;
  const uint64_t e4 = edge_after(e3 + (13 + ceil8(8 * queries)) * 2000);
  EXPECT_EQ(vp::to_ps(c.start), e0);
  EXPECT_EQ(vp::to_ps(c.end), e4);
  EXPECT_EQ(c.read_cycles, e2 / 8000);
  EXPECT_EQ(c.compare_cycles, compare);
  EXPECT_EQ(c.write_cycles, (e4 - e3) / 8000);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_READ_CYCLES), e2 / 8000);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_COMPARE_CYCLES), compare);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_WRITE_CYCLES), (e4 - e3) / 8000);
  // The lanes share the work: the busiest has about a quarter.
  const uint64_t all = lanes[0] + lanes[1] + lanes[2] + lanes[3];
  EXPECT_LT(compare, all / 4 + all / 20 + 4);
  EXPECT_NEAR(b.shared.stats.to_json()["matcher"]["compare_cycles_per_match"].get<double>(),
              static_cast<double>(compare) / static_cast<double>(c.comparisons), 1e-12);
}

TEST(HoofrMatchModel, PassesSplitAtTheStagingAndEachTakesItsOwnPhases) {
  // 4 x 4 cells of 2 keypoints each in both tables: a cell row is 8
  // keypoints, 256 bytes staged. Staging 1280 bytes: query rows 0-1 with
  // candidate rows 0-2 (40 descriptors) fit, rows 0-2 with 0-3 (56) do
  // not; then rows 2-3 with candidate rows 1-3 (40). Two passes, each
  // read -> compare -> write; on one lane each comparison is a clock.
  std::mt19937 random(162);
  Bench b(matcher(1, 1280));
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  const MatchTable previous = even_table(random, 4, 4, 2), current = even_table(random, 4, 4, 2);
  b.program(previous, current);
  b.start();
  ASSERT_EQ(b.commands.size(), 1u);
  const vp::HoofrMatchIp::Command& c = b.commands[0];
  EXPECT_EQ(c.passes, 2u);
  expect_results_equal_core(b.results(32), previous, current, "two passes");
  const auto results = b.results(32);
  uint64_t pass_work[2] = {};
  for (size_t q = 0; q < 32; ++q) pass_work[q / 16] += 1 + results[q].candidates;
  // Candidates of a query (2 per cell): in a corner cell 4 cells x 2, on an
  // edge 6 x 2, inside 9 x 2. Row 0: two corner and two edge cells, 2
  // queries each; row 1: two edge and two inner cells; each query 1 setup clock.
  EXPECT_EQ(pass_work[0], 16 + (4 * 8 + 4 * 12) + (4 * 12 + 4 * 18));
  const uint64_t e1 = edge_after((14 + 2 * ceil8(2 * 17)) * 2000);
  const uint64_t e2 = edge_after(e1 + (14 + ceil8(48 * 24) + ceil8(48 * 16)) * 2000);
  const uint64_t e3 = e2 + (pass_work[0] + 4) * 8000;
  const uint64_t e4 = edge_after(e3 + (13 + ceil8(8 * 16)) * 2000);
  const uint64_t e5 = edge_after(e4 + (14 + ceil8(48 * 24) + ceil8(48 * 16)) * 2000);
  const uint64_t e6 = e5 + (pass_work[1] + 4) * 8000;
  const uint64_t e7 = edge_after(e6 + (13 + ceil8(8 * 16)) * 2000);
  EXPECT_EQ(vp::to_ps(c.end), e7);
  EXPECT_EQ(c.read_cycles, (e2 + e5 - e4) / 8000);
  EXPECT_EQ(c.compare_cycles, pass_work[0] + pass_work[1] + 8);
  EXPECT_EQ(c.write_cycles, (e4 - e3 + e7 - e6) / 8000);
}

TEST(HoofrMatchModel, ABadIndexStopsTheCommandAtItsEntry) {
  std::mt19937 random(163);
  Bench b;
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  const MatchTable previous = random_table(random, 24, 14), current = random_table(random, 24, 14);
  b.program(previous, current);
  // The candidate count one short of the index's last entry.
  b.cpu.write(HOOFR_MATCH_CANDIDATE_COUNT, static_cast<uint32_t>(current.descriptors.size() - 1));
  b.start();
  ASSERT_EQ(b.commands.size(), 1u);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_STATUS), HOOFR_MATCH_STATUS_ERROR);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR), HOOFR_MATCH_ERROR_INDEX);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR_ADDRESS), kCandidateIndex + 2 * 24 * 14);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_IRQ_STATUS), HOOFR_MATCH_IRQ_ERROR);
  EXPECT_EQ(b.interrupts, 1);
  // An entry below the one before it: the query index's entry 5.
  const uint16_t low = 0;
  b.memory.storage().write(kQueryIndex + 2 * 5, &low, 2);
  b.cpu.write(HOOFR_MATCH_CANDIDATE_COUNT, static_cast<uint32_t>(current.descriptors.size()));
  uint16_t before = 0;
  b.memory.storage().read(kQueryIndex + 2 * 4, &before, 2);
  ASSERT_GT(before, 0) << "the test needs a keypoint in cells 0-3";
  b.start();
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR_ADDRESS), kQueryIndex + 2 * 5);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_COMMANDS), 2u);
}

TEST(HoofrMatchModel, ABusErrorStopsTheCommandAndNamesTheAddress) {
  std::mt19937 random(164);
  Bench b;
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  const MatchTable previous = random_table(random, 24, 14), current = random_table(random, 24, 14);
  b.program(previous, current);
  b.cpu.write(HOOFR_MATCH_RESULTS, 0x10000000u);  // beyond the 4 MiB memory
  b.start();
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_STATUS), HOOFR_MATCH_STATUS_ERROR);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR), HOOFR_MATCH_ERROR_BUS);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR_ADDRESS), 0x10000000u);
}

TEST(HoofrMatchModel, ARowBeyondTheStagingAndAnEmptyGridAreRefused) {
  std::mt19937 random(165);
  Bench b(matcher(4, 1024));
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  // Row 0 alone: 4 cells x 10 queries and rows 0-1 of candidates, 120 x 32 bytes.
  const MatchTable previous = even_table(random, 4, 4, 10), current = even_table(random, 4, 4, 10);
  b.program(previous, current);
  b.start();
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR), HOOFR_MATCH_ERROR_STAGING);
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR_ADDRESS), 0u);  // the cell row
  b.cpu.write(HOOFR_MATCH_GRID, 0);
  b.start();
  EXPECT_EQ(b.cpu.read(HOOFR_MATCH_ERROR), HOOFR_MATCH_ERROR_GRID);
  EXPECT_EQ(b.commands.size(), 2u);
}

TEST(HoofrMatchModel, RegistersFollowTheirTableWithTheScenariosResetValues) {
  test::ServiceSet shared;
  vp::HoofrMatchIp ip("ip", shared.services, matcher(3, 32768), 8);
  test::AtMemory memory("memory");
  ip.master.socket.bind(memory.socket);
  test::RegisterPort cpu(ip);
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  test::expect_register_table_behaviour(
      ip, cpu, {{HOOFR_MATCH_LANES, 3}, {HOOFR_MATCH_STAGING_BYTES, 32768}});
}

TEST(HoofrMatchModel, TheStagingIsACopyPerTwoLanesEachAtLeastFourBram36Wide) {
  test::ServiceSet shared;
  vp::HoofrMatchIp four("four", shared.services, matcher(4, 65536), 8);
  vp::HoofrMatchIp one("one", shared.services, matcher(1, 8192), 8);
  test::AtMemory memory_four("memory_four"), memory_one("memory_one");
  four.master.socket.bind(memory_four.socket);
  one.master.socket.bind(memory_one.socket);
  EXPECT_EQ(four.staging_bram36(), 2u * 16u);
  EXPECT_EQ(one.staging_bram36(), 4u);  // 8 KiB deep, but 256 bits wide
  EXPECT_EQ(shared.stats.to_json()["ips"]["four"]["staging_bram36"], 32);
}
