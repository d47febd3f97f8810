#include "traffic_config.h"

namespace vp::config {

void bind(Binder& b, TrafficConfig& c) {
  b.value(
      field("name", c.name, "master name, used in metrics.json and trace.json").must_be_given());
  b.value(field("port", c.port, "the bus port (platform.bus.ports.N.name) the generator drives"));
  b.value(field("read_fraction", c.read_fraction, "fraction of transactions that are reads")
              .range(0, 1));
  b.value(choice("pattern", c.pattern, {"sequential", "strided", "random"},
                 "address pattern inside [base, base + size)"));
  b.value(address("base", c.base, "first address of the region the generator touches"));
  b.value(field("size", c.size, "size of the region; addresses wrap inside it").at_least(1));
  b.value(field("stride", c.stride, "address step of the strided pattern").at_most(1ull << 32));
  b.value(field("burst_bytes", c.burst_bytes, "bytes per transaction").range(1, 4096));
  b.value(field("bandwidth_MBps", c.bandwidth_MBps,
                "target bandwidth in MB/s (10^6 bytes/s); 0 = back-to-back")
              .range(0, 1e6));
  b.value(field("outstanding", c.outstanding, "transactions in flight at most").range(1, 256));
  b.value(field("qos", c.qos, "AxQOS of every transaction (qos arbitration: higher first)")
              .at_most(15));
  b.value(field("on", c.on,
                "bursty traffic: issue during `on`, then pause for `off`; 0 s = always on"));
  b.value(field("off", c.off, "bursty traffic: pause after each `on` period"));
  b.value(field("start", c.start, "time of the first transaction"));
  b.value(
      field("stop", c.stop, "no transaction is issued at or after this time; 0 s = never stop"));
}

}  // namespace vp::config
