#include "bus_config.h"

namespace vp::config {

void bind(Binder& b, BusPortConfig& c) {
  b.value(field("name", c.name, "port name, used by traffic.N.port").must_be_given());
  b.value(field("clock", c.clock, "clock of the port's AXI channels").range(1e6, 2e9));
  b.value(field("width_bits", c.width_bits, "data width of the port").range(8, 1024));
  b.value(field("ddr_port", c.ddr_port,
                "the DDR controller port (platform.ddr.ports.N.name) it feeds"));
  b.value(field("read_outstanding", c.read_outstanding, "reads in flight the port accepts")
              .range(1, 256));
  b.value(field("write_outstanding", c.write_outstanding, "writes in flight the port accepts")
              .range(1, 256));
  b.value(
      field(
          "request_latency_cycles", c.request_latency_cycles,
          "port clocks from the end of the address beat (write: the last data beat) to the switch")
          .at_most(1000));
  b.value(field("response_latency_cycles", c.response_latency_cycles,
                "port clocks from the memory's response to the port's response channel")
              .at_most(1000));
  b.value(
      field("priority", c.priority, "fixed_priority arbitration: higher goes first").at_most(15));
}

void bind(Binder& b, BusConfig& c) {
  b.value(field("clock", c.clock,
                "switch clock: at most one burst forwarded per clock and DDR port channel")
              .range(1e6, 2e9));
  b.value(choice("arbitration", c.arbitration, {"round_robin", "fixed_priority", "qos"},
                 "per DDR port and channel: round_robin; fixed_priority (ports.N.priority); qos "
                 "(higher AxQOS first, round robin within a level)"));
  b.value(
      field("max_burst_beats", c.max_burst_beats,
            "longest burst forwarded (AXI3: 16); longer ones, and any crossing 4 KiB, are split")
          .range(1, 256));
  bind_list(b, "ports", "AXI ports where masters attach, one master each", c.ports);
}

}  // namespace vp::config
