// DDR3 device timing against the JEDEC rules worked through by hand with the
// DDR3-1066E defaults: CL 7, CWL 6, tRCD 7, tRP 7, tRAS 20, tWR 8, tWTR 4,
// tRTP 4, tCCD 4, tRRD 6, tFAW 27, tRFC 86, tREFI 4160, BL8 (4 clocks).
#include <gtest/gtest.h>

#include "vp/mem/ddr3_timing.h"

using vp::ddr3_map;
using vp::Ddr3Device;
using vp::Ddr3Location;
using vp::Ddr3Params;
using Kind = vp::Ddr3Schedule::Kind;

namespace {
Ddr3Location at(uint64_t bank, uint64_t row) {
  return Ddr3Location{bank, row, 0};
}
}  // namespace

TEST(Ddr3Map, RowBankColumnOrder) {
  const Ddr3Params p;
  EXPECT_EQ(p.row_bytes(), 4096u);
  EXPECT_EQ(ddr3_map(p, 4).column, 1u);
  EXPECT_EQ(ddr3_map(p, 4095).column, 1023u);
  EXPECT_EQ(ddr3_map(p, 4096).bank, 1u);
  EXPECT_EQ(ddr3_map(p, 4096).row, 0u);
  EXPECT_EQ(ddr3_map(p, 8 * 4096).bank, 0u);
  EXPECT_EQ(ddr3_map(p, 8 * 4096).row, 1u);
  EXPECT_EQ(ddr3_map(p, (512u << 20) - 1).row, 16383u);  // 14 row bits for 512 MiB
}

TEST(Ddr3Device, ClosedBankThenRowHitThenRowMiss) {
  const Ddr3Params p;
  Ddr3Device d(p);
  // Closed bank: ACT at 0, RD at tRCD = 7, data 7 + CL = 14 .. 18.
  auto a = d.access(0, at(0, 5), 1, false);
  EXPECT_EQ(a.kind, Kind::Closed);
  EXPECT_EQ(a.activate, 0u);
  EXPECT_EQ(a.first_cas, 7u);
  EXPECT_EQ(a.data_start, 14u);
  EXPECT_EQ(a.data_end, 18u);
  // Row hit: RD no earlier than 7 + tCCD = 11; data follows back to back.
  auto b = d.access(8, at(0, 5), 1, false);
  EXPECT_EQ(b.kind, Kind::Hit);
  EXPECT_EQ(b.first_cas, 11u);
  EXPECT_EQ(b.data_start, 18u);
  EXPECT_EQ(b.data_end, 22u);
  // Row miss: PRE waits for tRAS after ACT (20; RD + tRTP = 15 is earlier),
  // ACT at 20 + tRP = 27, RD at 27 + tRCD = 34, data 41 .. 45.
  auto c = d.access(12, at(0, 6), 1, false);
  EXPECT_EQ(c.kind, Kind::Miss);
  EXPECT_EQ(c.precharge, 20u);
  EXPECT_EQ(c.activate, 27u);
  EXPECT_EQ(c.first_cas, 34u);
  EXPECT_EQ(c.data_end, 45u);
  EXPECT_TRUE(d.is_row_hit(at(0, 6)));
  EXPECT_FALSE(d.is_row_hit(at(0, 5)));
  EXPECT_EQ(d.data_busy_clocks(), 12u);
}

TEST(Ddr3Device, BurstsOfOneRequestFollowEveryTccd) {
  Ddr3Device d{Ddr3Params{}};
  auto s = d.access(0, at(2, 0), 4, false);  // 128 bytes: four BL8 bursts
  EXPECT_EQ(s.first_cas, 7u);
  EXPECT_EQ(s.last_cas, 7u + 3 * 4);
  EXPECT_EQ(s.data_start, 14u);
  EXPECT_EQ(s.data_end, 14u + 4 * 4);  // 16 data clocks, no gap
}

TEST(Ddr3Device, ReadWriteTurnarounds) {
  const Ddr3Params p;
  Ddr3Device d(p);
  d.access(0, at(0, 0), 1, false);  // RD at 7
  // RD -> WR: 7 + CL + tCCD + 2 - CWL = 7 + 7 + 4 + 2 - 6 = 14.
  auto w = d.access(8, at(0, 0), 1, true);
  EXPECT_EQ(w.first_cas, 14u);
  EXPECT_EQ(w.data_start, 14u + 6);
  EXPECT_EQ(w.data_end, 14u + 6 + 4);
  // WR -> RD: 14 + CWL + BL/2 + tWTR = 14 + 6 + 4 + 4 = 28.
  auto r = d.access(15, at(0, 0), 1, false);
  EXPECT_EQ(r.first_cas, 28u);
  // WR -> PRE: 14 + CWL + BL/2 + tWR = 32, so a miss now precharges at 32.
  auto m = d.access(29, at(0, 1), 1, false);
  EXPECT_EQ(m.precharge, 32u);  // (the read's RD + tRTP is 32 as well)
}

TEST(Ddr3Device, APrechargeWaitsForWriteRecovery) {
  // ACT at 0, WR at tRCD; the bank may precharge once the write's data is in
  // and tWR has passed: WR + CWL + BL/2 + tWR = 7 + 6 + 4 + 8 = 25, later
  // than tRAS (20) — nothing else holds it.
  const Ddr3Params p;
  Ddr3Device d(p);
  const auto w = d.access(0, at(1, 0), 1, true);
  ASSERT_EQ(w.first_cas, p.t_rcd);
  const uint64_t recovered = p.t_rcd + p.cwl + p.burst_clocks() + p.t_wr;
  ASSERT_GT(recovered, p.t_ras);
  EXPECT_EQ(recovered, 25u);
  EXPECT_EQ(d.access(p.t_rcd + 1, at(1, 1), 1, false).precharge, recovered);
}

TEST(Ddr3Device, ActivatesRespectTrrdAndTfaw) {
  Ddr3Device d{Ddr3Params{}};
  std::vector<uint64_t> acts;
  for (uint64_t bank = 0; bank < 5; ++bank)
    acts.push_back(d.access(0, at(bank, 0), 1, false).activate);
  // tRRD = 6 apart; the fifth ACT also waits for tFAW = 27 after the first.
  EXPECT_EQ(acts, (std::vector<uint64_t>{0, 6, 12, 18, 27}));
}

TEST(Ddr3Device, RefreshEveryTrefiClosesAllBanksForTrfc) {
  const Ddr3Params p;
  Ddr3Device d(p);
  d.access(0, at(0, 0), 1, false);
  EXPECT_EQ(d.refreshes(), 0u);
  // Due at 4160: PREA at 4160, REF at 4160 + tRP = 4167, banks busy until
  // 4167 + tRFC = 4253; the row is gone, so the access activates again.
  auto s = d.access(4160, at(0, 0), 1, false);
  EXPECT_EQ(d.refreshes(), 1u);
  EXPECT_EQ(s.kind, Kind::Closed);
  EXPECT_EQ(s.activate, 4253u);
  EXPECT_EQ(s.first_cas, 4260u);
  // Idle time still refreshes: three more due by 4 * 4160.
  d.refresh_until(4 * 4160);
  EXPECT_EQ(d.refreshes(), 4u);
}

TEST(Ddr3Device, TellsWhenEachBanksNextCommandCanIssue) {
  const Ddr3Params p;
  Ddr3Device d(p);
  // A closed device: an ACT can go at once.
  EXPECT_EQ(d.first_command_ready(at(0, 5), false), 0u);
  d.access(0, at(0, 5), 1, false);  // ACT bank 0 at 0, RD at tRCD
  // Bank 0, its open row: the next RD after tCCD; another row: its PRE after tRAS.
  EXPECT_EQ(d.first_command_ready(at(0, 5), false), p.t_rcd + p.t_ccd);
  EXPECT_EQ(d.first_command_ready(at(0, 6), false), p.t_ras);
  // Bank 1, closed: its ACT after tRRD from bank 0's.
  EXPECT_EQ(d.first_command_ready(at(1, 0), false), p.t_rrd);
  // Four ACTs in banks 1..3 at tRRD spacing: the fifth waits for tFAW after the first.
  for (uint64_t b = 1; b <= 3; ++b) d.access(b * p.t_rrd, at(b, 0), 1, false);
  EXPECT_EQ(d.first_command_ready(at(4, 0), false), std::max(p.t_faw, 4 * p.t_rrd));
}
