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
  b.value(field(
      "protocol_checks", c.protocol_checks,
      "check TLM-2.0 base-protocol and AXI rules on every bus socket; a violation ends the run"));
  b.value(field("dump_features", c.dump_features,
                "write features/frame_NNNNNN.csv: each feature list the firmware reports"));
  b.value(field("dump_tracks", c.dump_tracks,
                "write tracks.csv (frame,track,x,y,distance): the tracks the firmware reports"));
  bind_section(b, "trace", "what trace.json records", c.trace);
}

void bind(Binder& b, MemoryPreload& c) {
  b.value(file("file", c.file, "raw binary file copied into memory before time 0").must_be_given());
  b.value(
      address("address", c.address, "physical address of the file's first byte").must_be_given());
}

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
  b.value(choice(
      "scheduler", c.scheduler, {"fr_fcfs", "fcfs"},
      "ddr3: request queue order: fr_fcfs = oldest row hit first, then oldest; fcfs = oldest"));
  b.value(field(
      "qos_first", c.qos_first,
      "ddr3: requests with a higher AxQOS are scheduled first (the policy orders each level)"));
  b.value(field("queue_depth", c.queue_depth,
                "ddr3: request queue entries (a request holds one until its last column command)")
              .range(1, 1024));
  bind_list(b, "preload", "files copied into DDR before the run starts", c.preload);
}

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

void bind(Binder& b, CacheConfig& c) {
  b.value(field("size", c.size, "capacity (a power of two)").range(1024, 64ull << 20));
  b.value(field("ways", c.ways, "associativity (a power of two)").range(1, 64));
  b.value(field("line", c.line, "line size (a power of two; one burst on the CPU's port)")
              .range(8, 128));
}

void bind(Binder& b, CpuConfig& c) {
  b.value(field("clock", c.clock, "CPU clock").range(1e6, 5e9));
  b.value(field("cpi", c.cpi, "cycles per instruction: simulated time = instructions x cpi / clock")
              .range(0.1, 100));
  b.value(field("quantum_instructions", c.quantum_instructions,
                "instructions the ISS runs ahead of SystemC time before it synchronises")
              .range(100, 100000000));
  b.value(choice("memory_model", c.memory_model, {"dmi", "cache"},
                 "dmi: the CPU reads and writes DDR directly (no bus traffic, fastest); cache: "
                 "a cache model whose line fills and write-backs go over the bus"));
  bind_section(b, "cache", "the cache model (memory_model: cache)", c.cache);
}

void bind(Binder& b, SoftwareConfig& c) {
  b.value(
      field("firmware", c.firmware,
            "the firmware the CPU runs: an app name (hello) or a path to an ELF; unset: no CPU"));
  b.value(name_list("dump_symbols", c.dump_symbols,
                    "firmware symbols (data objects) whose memory is written to symbols/NAME.bin "
                    "when the run ends, as the CPU sees it"));
  bind_section(b, "mapping", "where each vision stage runs: hw (its IP) or sw (the CPU)",
               c.mapping);
  bind_section(b, "track", "the feature tracker (the track app)", c.track);
}

void bind(Binder& b, SoftwareConfig::Track& c) {
  b.value(field("max_tracks", c.max_tracks, "tracks kept at most").range(1, 64));
  b.value(field("drop_late_frames", c.drop_late_frames,
                "behind the camera, take the newest complete frame and count the skipped; false: "
                "every frame in order (the VDMA ring must be deep enough)"));
  b.value(field("window", c.window, "search window half-size in pixels (grows with each miss)")
              .range(1, 64));
  b.value(field("max_distance", c.max_distance, "a match's Hamming distance at most (of 128)")
              .at_most(128));
  b.value(field("max_misses", c.max_misses, "misses in a row after which a track is dropped")
              .range(0, 100));
  b.value(field("min_separation", c.min_separation,
                "new tracks start at least this many pixels from existing ones")
              .range(0, 1000));
}

void bind(Binder& b, SoftwareConfig::Mapping& c) {
  b.value(choice("extract", c.extract, {"hw", "sw"},
                 "feature extraction: hw (the FAST + BRIEF IP) or sw (the same algorithm on the "
                 "CPU, over the frame the VDMA wrote)"));
  b.value(choice("correlate", c.correlate, {"hw", "sw"},
                 "descriptor search in windows: hw (the correlator IP) or sw (the CPU, over the "
                 "frame the VDMA wrote)"));
}

void bind(Binder& b, FastBriefConfig& c) {
  b.value(field("enabled", c.enabled,
                "put the FAST + BRIEF IP in the platform (camera stream in, records into the "
                "AXI DMA's S2MM channel)"));
  b.value(
      field("threshold", c.threshold, "FAST threshold t (THRESHOLD's reset value)").at_most(255));
  b.value(field("nms", c.nms, "3 x 3 non-maximum suppression (CONTROL.NMS's reset value)"));
  b.value(field("max_features", c.max_features,
                "features sent per frame at most; later ones are dropped (MAX_FEATURES's reset "
                "value)")
              .range(1, 65535));
  b.value(field("pipeline_latency", c.pipeline_latency,
                "pixel clocks from a feature's last window pixel to its record in the FIFO")
              .range(1, 1024));
  b.value(field("fifo", c.fifo, "the output FIFO in front of the stream").range(48, 1 << 20));
}

void bind(Binder& b, CorrelatorConfig& c) {
  b.value(field("enabled", c.enabled,
                "put the BRIEF correlator IP in the platform (camera stream in)"));
  b.value(field("n", c.n, "correlator cores (the paper's 20)").range(1, 64));
  b.value(choice("popcount", c.popcount, {"adder_tree", "lut6", "bram"},
                 "128-bit popcount: adder_tree (7 stages, 150.921 MHz), lut6 (5 stages, "
                 "160.436 MHz), bram (3 stages, 140 MHz)"));
  b.value(field("scheduler", c.scheduler,
                "let a core serve several windows that share no row (more slots than cores)"));
  b.value(field("allow_overclock", c.allow_overclock,
                "a pixel clock above the popcount's fmax is a warning instead of an error"));
}

void bind(Binder& b, IpsConfig& c) {
  bind_section(b, "fast_brief", "the FAST + BRIEF extractor IP (seed 001)", c.fast_brief);
  bind_section(b, "correlator", "the N-core BRIEF correlator IP (seed 001)", c.correlator);
}

void bind(Binder& b, PlatformConfig& c) {
  bind_section(b, "cpu",
               "the Cortex-A9 instruction-set simulator (used when software.firmware is set)",
               c.cpu);
  bind_section(b, "bus", "the AXI interconnect in front of the DDR", c.bus);
  bind_section(b, "ddr", "external DDR memory", c.ddr);
  bind_section(b, "vdma", "the AXI VDMA write channel: camera frames into DDR", c.vdma);
  bind_section(b, "dma", "the AXI DMA: memory to stream and stream to memory", c.dma);
}

void bind(Binder& b, DmaConfig& c) {
  b.value(field("enabled", c.enabled, "put the AXI DMA in the platform"));
  b.value(field("port", c.port, "the bus port (platform.bus.ports.N.name) its AXI master drives"));
  b.value(
      field("clock", c.clock, "the DMA's clock: stream beats and the delay timer").range(1e6, 1e9));
  b.value(field("stream_bytes", c.stream_bytes, "AXI4-Stream data width, bytes per clock")
              .range(1, 128));
  b.value(
      field("max_burst_beats", c.max_burst_beats, "longest burst, in data beats").range(1, 256));
  b.value(field("outstanding", c.outstanding, "transactions in flight at most").range(1, 64));
  b.value(
      field("loopback_fifo", c.loopback_fifo, "the FIFO from the MM2S stream to the S2MM stream")
          .range(64, 1 << 24));
  b.value(field("scatter_gather", c.scatter_gather,
                "descriptor chains (C_INCLUDE_SG); false: simple mode (address and length)"));
}

void bind(Binder& b, VdmaConfig& c) {
  b.value(field("enabled", c.enabled, "put the VDMA in the platform, fed by the camera"));
  b.value(field("port", c.port, "the bus port (platform.bus.ports.N.name) its AXI master drives"));
  b.value(field("line_buffer", c.line_buffer,
                "stream FIFO in front of the AXI master; a line that does not fit is dropped")
              .range(64, 1 << 20));
  b.value(field("max_burst_beats", c.max_burst_beats, "longest write burst, in data beats")
              .range(1, 256));
  b.value(field("outstanding", c.outstanding, "writes in flight at most").range(1, 64));
}

void bind(Binder& b, CameraConfig& c) {
  b.value(field("width", c.width, "active pixels per line").range(16, 8192));
  b.value(field("height", c.height, "active lines per frame").range(16, 8192));
  b.value(field("h_total", c.h_total, "pixel clocks per line, active + horizontal blanking")
              .range(16, 16384));
  b.value(
      field("v_total", c.v_total, "lines per frame, active + vertical blanking").range(16, 16384));
  b.value(field("pclk_hz", c.pclk_hz, "pixel clock, with its unit (25.175 MHz)").range(1e5, 1e9));
  b.value(field("fps", c.fps,
                "frame rate; 0 = free-running at pclk_hz / (h_total * v_total); otherwise "
                "extra vertical blanking stretches each frame to round(pclk_hz / fps) clocks")
              .range(0, 10000));
  b.value(field("start", c.start, "time of the first pixel of frame 0"));
  b.value(choice("mode", c.mode, {"line", "pixel"},
                 "line: a stream transaction per active line, carrying each pixel's time; pixel: "
                 "one per pixel clock (slow; proves line mode exact)"));
  b.value(choice("format", c.format, {"grey8"}, "pixel format: 8-bit grey"));
  bind_section(b, "source", "where the images come from", c.source);
}

void bind(Binder& b, CameraSourceConfig& c) {
  b.value(choice("kind", c.kind, {"synthetic", "folder", "tum", "euroc", "kitti"},
                 "synthetic: a rendered 3-D room with exact ground truth; folder: images in name "
                 "order; tum, euroc, kitti: those data sets' layouts, with their ground truth"));
  b.value(field("path", c.path, "the folder or data-set root (relative to the scenario file)"));
  b.value(choice("size_policy", c.size_policy, {"error", "resize", "crop"},
                 "an image whose size is not the camera's: error, resize (area), or crop "
                 "(centred)"));
  b.value(choice("scene", c.scene, {"room", "room_box"},
                 "synthetic: a textured room; room_box adds a textured box on the floor"));
  b.value(choice("trajectory", c.trajectory, {"circle", "line", "shake", "rotation"},
                 "synthetic: circle (looking outwards), line (back and forth), shake (hand-held "
                 "jitter around a point), rotation (turning on the spot)"));
  b.value(field("fov_deg", c.fov_deg, "synthetic: horizontal field of view").range(10, 150));
  b.value(field("speed_mps", c.speed_mps, "synthetic: speed along the trajectory").range(0, 10));
  b.value(field("noise_sigma", c.noise_sigma, "synthetic: Gaussian noise, grey levels (seeded)")
              .range(0, 100));
  b.value(field("blur_sigma", c.blur_sigma, "synthetic: Gaussian blur, pixels").range(0, 20));
}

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

void bind(Binder& b, Scenario& c) {
  bind_section(b, "platform", "processor, bus and memory", c.platform);
  bind_section(b, "ips", "the vision IPs in the programmable logic", c.ips);
  bind_section(b, "camera", "the camera's video timing", c.camera);
  bind_list(b, "traffic", "traffic generators: AXI masters that load the bus", c.traffic);
  bind_section(b, "software", "what the CPU runs", c.software);
  bind_section(b, "run", "how long to run, the seed and the trace", c.run);
}

}  // namespace config
}  // namespace vp
