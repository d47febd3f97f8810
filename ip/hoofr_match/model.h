// The HOOFR matcher IP (registers and table formats in regs.h), memory to
// memory: a command reads the two cell indexes, then, pass by pass over the
// query cell rows, the records of a band of query rows and of their
// candidate rows into the staging buffer, compares on `lanes` lanes (the
// queries of the pass dealt in turn, one 256-bit XOR + popcount per lane per
// clock) and writes the band's results. Phases follow one another, each
// starting on a clock edge, so a command's time is the sum of its reads
// (what the bus gives), its comparisons and its writes (README.md).
#pragma once

#include <functional>
#include <systemc>
#include <vector>

#include "ip/hoofr_match/config.h"
#include "ip/hoofr_match/core.h"
#include "ip/hoofr_match/regs.h"
#include "vp/bus/axi_master.h"
#include "vp/bus/device.h"
#include "vp/kernel/clock.h"

namespace vp {

// irq: a rising edge when a command ends (with CONTROL.IRQ_DONE).
class HoofrMatchIp : public Device {
 public:
  AxiMasterPort master;

  // Each command's figures as it ends (for tests and tools).
  struct Command {
    sc_core::sc_time start, end;  // the first clock edge after START, the edge after the last write
    uint64_t read_cycles = 0, compare_cycles = 0, write_cycles = 0;
    uint64_t comparisons = 0, queries = 0, passes = 0;
    uint32_t error = HOOFR_MATCH_ERROR_NONE;
  };
  std::function<void(const Command&)> on_command;

  // `bus_bytes`: the data width of the port its master drives.
  HoofrMatchIp(sc_core::sc_module_name name, const Services& services,
               const HoofrMatchConfig& config, unsigned bus_bytes);

  const ClockDomain& clock() const { return clock_; }
  uint64_t staging_bram36() const;

 private:
  struct Table {
    uint64_t records = 0, index = 0;
    uint32_t count = 0;
    std::vector<uint16_t> offsets;  // the cell index as read
  };

  void engine();
  Command run_command();
  // Issues the pieces of one access (4 KiB and burst limits); settle() waits
  // for the phase's last response, then for the next clock edge, and says
  // whether every response was OK (else error_address_).
  void transfer(bool write, uint64_t address, uint8_t* data, uint64_t bytes);
  bool settle();
  uint64_t cycles_since(const sc_core::sc_time& from) const;
  // The staging bytes of query rows [a, b] and their candidate rows.
  uint64_t pass_bytes(int a, int b) const;
  bool index_problem(const Table& t, uint64_t* bad_address) const;
  void finish(Command& c);

  HoofrMatchConfig config_;
  ClockDomain clock_;
  uint32_t &control_, &irq_status_, &grid_;
  uint32_t &error_, &error_address_reg_, &comparisons_reg_, &passes_reg_;
  uint32_t &read_cycles_reg_, &compare_cycles_reg_, &write_cycles_reg_, &commands_reg_;
  bool busy_ = false, done_ = false, failed_ = false;
  sc_core::sc_event start_event_;

  int cells_x_ = 0, cells_y_ = 0;
  Table query_, candidate_;
  hoofr::MatchTable candidates_;  // descriptors as staged, the index
  std::vector<hoofr::MatchDescriptor> query_descriptors_;
  std::vector<uint8_t> staging_bytes_,
      query_bytes_;  // records as read, before their descriptors are kept
  std::vector<uint8_t> result_bytes_;
  unsigned in_flight_ = 0;
  bool bus_error_ = false;
  sc_core::sc_time last_response_;
  uint64_t error_address_ = 0;
  sc_core::sc_event responses_done_;

  Counter &commands_, &queries_, &comparisons_, &errors_;
  Histogram &command_time_, &read_time_, &compare_time_, &write_time_, &passes_;
  uint64_t total_cycles_ = 0, total_compare_cycles_ = 0, total_comparisons_ = 0;
  TraceTrack commands_track_, phases_track_;
  WaveSignal* busy_wave_ = wave("busy");  // waves.vcd: STATUS.BUSY
  WaveSignal* done_wave_ = wave("done");  // and STATUS.DONE
};

}  // namespace vp
