#include "scenario.h"

#include "binder.h"
#include "vp/kernel/trace_categories.h"

namespace vp {

std::string SourceMap::where(const std::string& path) const {
  std::string p = path;
  while (true) {
    auto it = where_.find(p);
    if (it != where_.end()) return it->second;
    auto dot = p.rfind('.');
    if (dot == std::string::npos) break;
    p.resize(dot);
  }
  return file_;
}

namespace config {

void bind(Binder& b, TraceConfig& c) {
  b.value(
      choice_list("categories", c.categories, trace_category_choices(),
                  "trace categories written to trace.json; [] traces nothing, [all] everything"));
  b.value(field("counter_window", c.counter_window,
                "window over which counter tracks (bandwidth, utilisation) are averaged")
              .at_least(1000));
}

void bind(Binder& b, RunConfig& c) {
  b.value(field("frames", c.frames, "stop after this many frames are done; 0 = no frame limit")
              .at_most(1000000));
  b.value(field("sim_time", c.sim_time, "stop at this simulated time; 0 s = no time limit")
              .at_most(3600.0L * 1e12L));
  b.value(field("seed", c.seed, "seed of every random choice in the run"));
  bind_section(b, "trace", "what trace.json records", c.trace);
}

void bind(Binder& b, MemoryPreload& c) {
  b.value(file("file", c.file, "raw binary file copied into memory before time 0").must_be_given());
  b.value(
      address("address", c.address, "physical address of the file's first byte").must_be_given());
}

void bind(Binder& b, DdrConfig& c) {
  b.value(choice("model", c.model, {"fixed_latency"},
                 "timing model: fixed_latency = fixed access latency plus a shared data bus"));
  b.value(address("base", c.base, "physical base address of the DDR"));
  b.value(field("size", c.size, "DDR capacity").range(4096, 4.0L * (1ull << 30)));
  b.value(field("clock", c.clock, "DDR clock (tCK = 1 / clock)").range(1e6, 2e9));
  b.value(field("width_bits", c.width_bits, "data bus width of the DDR interface").range(8, 512));
  b.value(
      field("transfers_per_clock", c.transfers_per_clock, "data transfers per clock (2 for DDR)")
          .range(1, 2));
  b.value(field("read_latency_cycles", c.read_latency_cycles,
                "clocks from accepting a read to its first data beat")
              .at_most(10000));
  b.value(field("write_latency_cycles", c.write_latency_cycles,
                "clocks from accepting a write to its first data beat")
              .at_most(10000));
  bind_list(b, "preload", "files copied into DDR before the run starts", c.preload);
}

void bind(Binder& b, PlatformConfig& c) {
  bind_section(b, "ddr", "external DDR memory", c.ddr);
}

void bind(Binder& b, CameraConfig& c) {
  b.value(field("width", c.width, "active pixels per line").range(16, 8192));
  b.value(field("height", c.height, "active lines per frame").range(16, 8192));
  b.value(field("h_total", c.h_total, "pixel clocks per line, active + horizontal blanking")
              .range(16, 16384));
  b.value(
      field("v_total", c.v_total, "lines per frame, active + vertical blanking").range(16, 16384));
  b.value(field("pixel_clock", c.pixel_clock, "pixel clock").range(1e5, 1e9));
  b.value(field("fps", c.fps,
                "frame rate; 0 = free-running at pixel_clock / (h_total * v_total); otherwise "
                "extra vertical blanking stretches each frame to round(pixel_clock / fps) clocks")
              .range(0, 10000));
  b.value(field("start", c.start, "time of the first pixel of frame 0"));
}

void bind(Binder& b, TrafficConfig& c) {
  b.value(
      field("name", c.name, "master name, used in metrics.json and trace.json").must_be_given());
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
  b.value(field("start", c.start, "time of the first transaction"));
  b.value(
      field("stop", c.stop, "no transaction is issued at or after this time; 0 s = never stop"));
}

void bind(Binder& b, Scenario& c) {
  bind_section(b, "platform", "processor, bus and memory", c.platform);
  bind_section(b, "camera", "the camera's video timing", c.camera);
  bind_list(b, "traffic", "traffic generators: AXI masters that load the bus", c.traffic);
  bind_section(b, "run", "how long to run, the seed and the trace", c.run);
}

}  // namespace config
}  // namespace vp
