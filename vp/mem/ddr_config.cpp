#include "ddr_config.h"

namespace vp::config {

void bind(Binder& b, Ddr3Params& c) {
  b.value(field("cl", c.cl, "CAS latency: RD to first read data, clocks").range(1, 64));
  b.value(field("cwl", c.cwl, "CAS write latency: WR to first write data, clocks").range(1, 64));
  b.value(field("t_rcd", c.t_rcd, "ACT to RD/WR, clocks").range(1, 256));
  b.value(field("t_rp", c.t_rp, "PRE to ACT, clocks").range(1, 256));
  b.value(field("t_ras", c.t_ras, "ACT to PRE, clocks").range(1, 1024));
  b.value(field("t_wr", c.t_wr, "end of write data to PRE (write recovery), clocks").range(1, 256));
  b.value(field("t_wtr", c.t_wtr, "end of write data to RD, clocks").range(1, 256));
  b.value(field("t_rtp", c.t_rtp, "RD to PRE, clocks").range(1, 256));
  b.value(field("t_ccd", c.t_ccd, "column command to column command, clocks").range(1, 64));
  b.value(field("t_rrd", c.t_rrd, "ACT to ACT in different banks, clocks").range(1, 256));
  b.value(field("t_faw", c.t_faw, "window holding at most four ACTs, clocks").range(1, 1024));
  b.value(field("t_rfc", c.t_rfc, "REF to the next command, clocks").range(1, 4096));
  b.value(field("t_refi", c.t_refi, "average interval between REF commands, clocks")
              .range(100, 1000000));
  b.value(
      field("burst_length", c.burst_length, "BL: data transfers per column command").range(2, 16));
  b.value(field("banks", c.banks, "banks per rank").range(1, 64));
  b.value(field("columns", c.columns, "columns per row (row = columns x bus width bytes)")
              .range(64, 65536));
}

void bind(Binder& b, MemoryPreload& c) {
  b.value(file("file", c.file, "raw binary file copied into memory before time 0").must_be_given());
  b.value(
      address("address", c.address, "physical address of the file's first byte").must_be_given());
}

void bind(Binder& b, DdrPortConfig& c) {
  b.value(
      field("name", c.name, "port name, used by platform.bus.ports.N.ddr_port").must_be_given());
  b.value(field("queue_depth", c.queue_depth, "requests the port queue holds").range(1, 1024));
  b.value(field("priority", c.priority, "fixed_priority port arbitration: higher goes first")
              .at_most(15));
}

void bind(Binder& b, DdrConfig& c) {
  b.value(choice("model", c.model, {"ddr3", "fixed_latency"},
                 "timing model: ddr3 = banks, rows, refresh and a scheduler; fixed_latency = fixed "
                 "access latency plus a shared data bus"));
  b.value(address("base", c.base, "physical base address of the DDR"));
  b.value(field("size", c.size, "DDR capacity").range(4096, 4.0L * (1ull << 30)));
  b.value(field("clock", c.clock, "DDR clock (tCK = 1 / clock)").range(1e6, 2e9));
  b.value(field("width_bits", c.width_bits, "data bus width of the DDR interface").range(8, 512));
  b.value(
      field("transfers_per_clock", c.transfers_per_clock, "data transfers per clock (2 for DDR)")
          .range(1, 2));
  b.value(field("read_latency_cycles", c.read_latency_cycles,
                "fixed_latency: clocks from accepting a read to its first data beat")
              .at_most(10000));
  b.value(field("write_latency_cycles", c.write_latency_cycles,
                "fixed_latency: clocks from accepting a write to its first data beat")
              .at_most(10000));
  bind_section(b, "timing", "ddr3: device timing in DDR clocks (JEDEC JESD79-3 names)", c.timing);
  bind_list(b, "ports", "ddr3: controller ports, each with its own queue", c.ports);
  b.value(choice("port_arbitration", c.port_arbitration, {"round_robin", "fixed_priority"},
                 "ddr3: how port queues take turns to enter the request queue"));
  b.value(choice("scheduler", c.scheduler, {"fr_fcfs", "fr_fcfs_in_order", "fcfs"},
                 "ddr3: fr_fcfs = each clock, the oldest row hit whose column command can issue, "
                 "else the oldest request whose bank can take its next command (banks work in "
                 "parallel); fr_fcfs_in_order = oldest row hit, else oldest, one request at a "
                 "time (the scheduler before bank parallelism); fcfs = oldest, one at a time"));
  b.value(field(
      "qos_first", c.qos_first,
      "ddr3: requests with a higher AxQOS are scheduled first (the policy orders each level)"));
  b.value(field("queue_depth", c.queue_depth,
                "ddr3: request queue entries (a request holds one until its last column command)")
              .range(1, 1024));
  bind_list(b, "preload", "files copied into DDR before the run starts", c.preload);
}

}  // namespace vp::config
