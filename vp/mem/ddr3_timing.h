// DDR3 device timing: banks, rows, the command bus, the data bus and refresh,
// in controller clock cycles (tCK). Plain C++, no SystemC: the controller
// module asks it when each request's commands and data can happen, and it
// answers from the JEDEC rules (JESD79-3) between commands:
//
//   ACT -> RD/WR same bank          >= tRCD
//   ACT -> PRE same bank            >= tRAS
//   PRE -> ACT same bank            >= tRP
//   ACT -> ACT different banks      >= tRRD, and at most 4 ACTs in any tFAW
//   RD  -> RD / WR -> WR            >= tCCD (bursts of BL8 back to back)
//   RD  -> WR                       >= CL + tCCD + 2 - CWL
//   WR  -> RD                       >= CWL + BL/2 + tWTR
//   RD  -> PRE same bank            >= tRTP
//   WR  -> PRE same bank            >= CWL + BL/2 + tWR
//   REF: all banks precharged, then no command to any bank for tRFC; one REF
//        is due every tREFI.
//   one command per clock on the command bus (a later request's ACT may take
//   a free cycle before an earlier request's RD/WR, as controllers interleave).
//
// Read data occupies the data bus from RD + CL for BL/2 clocks; write data
// from WR + CWL for BL/2 clocks.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

namespace vp {

struct Ddr3Params {
  // Defaults: DDR3-1066E (7-7-7), tCK = 1.875 ns, 2 Gb x16 parts (Micron
  // MT41K128M16, the ZedBoard's DDR3) on a 32-bit bus; see vp/mem/README.md.
  uint64_t cl = 7;
  uint64_t cwl = 6;
  uint64_t t_rcd = 7;      // 13.125 ns
  uint64_t t_rp = 7;       // 13.125 ns
  uint64_t t_ras = 20;     // 37.5 ns
  uint64_t t_wr = 8;       // 15 ns
  uint64_t t_wtr = 4;      // max(4 nCK, 7.5 ns)
  uint64_t t_rtp = 4;      // max(4 nCK, 7.5 ns)
  uint64_t t_ccd = 4;      // 4 nCK
  uint64_t t_rrd = 6;      // max(4 nCK, 10 ns), 2 KB page
  uint64_t t_faw = 27;     // 50 ns, 2 KB page
  uint64_t t_rfc = 86;     // 160 ns for a 2 Gb part
  uint64_t t_refi = 4160;  // 7.8 us
  uint64_t burst_length = 8;
  uint64_t banks = 8;
  uint64_t columns = 1024;  // per row
  uint64_t bus_bytes = 4;   // bytes per transfer (32-bit interface)

  uint64_t burst_clocks() const { return burst_length / 2; }
  uint64_t burst_bytes() const { return burst_length * bus_bytes; }
  uint64_t row_bytes() const { return columns * bus_bytes; }
};

// Physical address -> bank/row/column. Row:bank:column order (columns in the
// low bits), so a sequential stream stays in one row for row_bytes and then
// moves to the next bank.
struct Ddr3Location {
  uint64_t bank;
  uint64_t row;
  uint64_t column;  // in bus-width units
};
Ddr3Location ddr3_map(const Ddr3Params& p, uint64_t offset);

// What the device did for one request: its commands and its data transfer.
struct Ddr3Schedule {
  enum class Kind { Hit, Miss, Closed };  // row open / other row open / bank idle
  Kind kind;
  uint64_t precharge = 0;  // cycle of PRE (Miss only)
  uint64_t activate = 0;   // cycle of ACT (Miss and Closed)
  uint64_t first_cas = 0;  // cycle of the first RD/WR
  uint64_t last_cas = 0;   // cycle of the last RD/WR
  uint64_t data_start = 0;
  uint64_t data_end = 0;  // cycle after the last data beat
};

class Ddr3Device {
 public:
  explicit Ddr3Device(const Ddr3Params& params);

  // Schedules `bursts` BL8 bursts in one row (read or write), none of whose
  // commands is earlier than cycle `now`. Performs any refresh due by then.
  Ddr3Schedule access(uint64_t now, const Ddr3Location& where, uint64_t bursts, bool write);

  // Would an access to `where` hit the open row right now?
  bool is_row_hit(const Ddr3Location& where) const;
  // The earliest cycle the first command of an access to `where` could issue
  // given the bank and the device as they are: RD/WR for a row hit (tRCD, tCCD,
  // the turnarounds), PRE for another open row (tRAS, tRTP, tWR), ACT for a
  // closed bank (tRP, tRFC, tRRD, tFAW). The command bus and a refresh due
  // first are left out (access() accounts for both).
  uint64_t first_command_ready(const Ddr3Location& where, bool write) const;
  // Performs every refresh due at or before `cycle` (call at the end of a run).
  void refresh_until(uint64_t cycle);

  uint64_t refreshes() const { return refreshes_; }
  uint64_t data_busy_clocks() const { return data_busy_; }
  const Ddr3Params& params() const { return p_; }

 private:
  struct Bank {
    bool open = false;
    uint64_t row = 0;
    uint64_t act_ready = 0;  // earliest ACT
    uint64_t pre_ready = 0;  // earliest PRE
    uint64_t cas_ready = 0;  // earliest RD/WR
  };
  uint64_t command_at(uint64_t earliest);   // next free command-bus cycle >= earliest
  uint64_t activate_at(uint64_t earliest);  // also respects tRRD and tFAW
  void do_refresh(uint64_t due);

  Ddr3Params p_;
  std::vector<Bank> banks_;
  // Command-bus cycles in use, from the oldest `now` on, in ascending order:
  // a handful at a time, so a sorted vector (no node per command).
  std::vector<uint64_t> booked_commands_;
  uint64_t next_read_cas_ = 0;        // earliest RD given earlier CAS commands
  uint64_t next_write_cas_ = 0;       // earliest WR given earlier CAS commands
  std::deque<uint64_t> recent_acts_;  // for tFAW
  uint64_t last_act_ = 0;
  bool any_act_ = false;
  uint64_t next_refresh_;
  uint64_t refreshes_ = 0;
  uint64_t data_busy_ = 0;
};

}  // namespace vp
