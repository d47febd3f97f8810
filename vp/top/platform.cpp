#include "platform.h"

#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "run_directory.h"
#include "vp/config/validate.h"
#include "vp/kernel/report.h"
#include "vp/periph/platform_map.h"
#include "vp/periph/simctrl/regs.h"

namespace vp {

namespace {
std::unique_ptr<ImageSource> image_source(const Scenario& s) {
  try {
    return make_image_source(s.camera, std::filesystem::path(s.file).parent_path().string(),
                             s.run.seed);
  } catch (const std::exception& e) {
    const std::string key =
        s.camera.source.kind == "synthetic" ? "camera.source" : "camera.source.path";
    throw std::runtime_error(s.source.where(key) + ": " + key + ": " + e.what());
  }
}
}  // namespace

Platform::Platform(sc_core::sc_module_name name, const Scenario& s, StatsRegistry& stats,
                   Tracer& tracer, FrameTable& frames, bool console,
                   const std::filesystem::path& output_dir)
    : sc_module(name),
      bus("bus", s.platform.bus, s.platform.ddr, stats, tracer, s.run.trace.counter_window),
      truth(output_dir),
      camera("camera", s.camera, image_source(s), truth, frames, stats, tracer),
      debug_socket("debug_socket"),
      services_{stats, tracer, frames},
      frames_(frames),
      dump_features_(s.run.dump_features),
      dump_tracks_(s.run.dump_tracks),
      output_dir_(output_dir) {
  const DdrConfig& d = s.platform.ddr;
  const bool check = s.run.protocol_checks;
  const unsigned max_beats = static_cast<unsigned>(s.platform.bus.max_burst_beats);
  if (d.model == "ddr3") {
    ddr3 = std::make_unique<Ddr3Controller>("ddr", d, stats, tracer, s.run.trace.counter_window);
  } else {
    fixed_ddr = std::make_unique<FixedLatencyMemory>("ddr", d, stats, "ddr", tracer,
                                                     s.run.trace.counter_window);
  }
  auto bind_to_ddr = [this](auto& initiator) {
    if (ddr3)
      initiator.bind(ddr3->socket);
    else
      initiator.bind(fixed_ddr->socket);
  };
  for (size_t i = 0; i < bus.ddr_sockets.size(); ++i) {
    if (check) {
      // The DDR ports are 64 bits wide on the Zynq-7020; bursts here must be legal AXI bursts.
      checkers.push_back(std::make_unique<ProtocolChecker>(
          ("check_ddr_" + std::to_string(i)).c_str(), 8, max_beats));
      bus.ddr_sockets[i]->bind(checkers.back()->target_socket);
      bind_to_ddr(checkers.back()->initiator_socket);
    } else {
      bind_to_ddr(*bus.ddr_sockets[i]);
    }
  }

  bind_to_ddr(debug_socket);
  ddr_base_ = d.base;
  ddr_size_ = d.size.bytes;

  // A bus master onto its port; with protocol checks, through a checker of the
  // master's side (the interconnect splits long transactions into legal bursts).
  auto attach_master = [&](auto& socket, const std::string& port, const std::string& master) {
    if (!check) {
      bus.attach(socket, port);
      return;
    }
    checkers.push_back(std::make_unique<ProtocolChecker>(
        ("check_" + master).c_str(), bus.port_bytes(bus.port_index(port)), max_beats,
        ProtocolChecker::Mode::Report, false));
    socket.bind(checkers.back()->target_socket);
    bus.attach(checkers.back()->initiator_socket, port);
  };

  if (s.platform.vdma.enabled) {
    const int port = bus.port_index(s.platform.vdma.port);
    vdma = std::make_unique<Vdma>("vdma", services_, s.platform.vdma, bus.port_bytes(port));
    camera.subscribe(*vdma);
    attach_master(vdma->master.socket, s.platform.vdma.port, "vdma");
  }

  if (s.platform.dma.enabled) {
    const int port = bus.port_index(s.platform.dma.port);
    dma = std::make_unique<AxiDma>("dma", services_, s.platform.dma, bus.port_bytes(port));
    attach_master(dma->master.socket, s.platform.dma.port, "dma");
  }

  if (s.ips.fast_brief.enabled) {
    // Camera stream in; its record stream into the DMA's S2MM channel (validated: a DMA).
    fast_brief = std::make_unique<FastBriefIp>("fast_brief", services_, s.ips.fast_brief, s.camera);
    camera.subscribe(*fast_brief);
    dma->take_s2mm_stream_from(fast_brief->output);
  }

  if (s.ips.correlator.enabled) {
    correlator =
        std::make_unique<CorrelatorIp>("correlator", services_, s.ips.correlator, s.camera);
    camera.subscribe(*correlator);
    const auto* v = correlator::popcount_variant(s.ips.correlator.popcount);
    if (static_cast<double>(s.camera.pclk_hz.hz) >
        v->fmax_hz)  // allowed by ips.correlator.allow_overclock
      report_warning(kMsgRun, "the pixel clock " + format_frequency(s.camera.pclk_hz) +
                                  " is above the correlator's fmax " +
                                  format_frequency(Frequency{static_cast<uint64_t>(v->fmax_hz)}) +
                                  " (popcount " + v->name +
                                  "): the hardware would not meet timing");
  }

  for (size_t i = 0; i < d.preload.size(); ++i) {
    const MemoryPreload& p = d.preload[i];
    try {
      ddr_storage().load_file(p.file, p.address - d.base);
    } catch (const std::exception& e) {
      throw std::runtime_error(
          s.source.where("platform.ddr.preload." + std::to_string(i) + ".file") +
          ": platform.ddr.preload." + std::to_string(i) + ".file: " + e.what());
    }
  }

  if (!s.software.firmware.empty()) {
    // CPU -> decoder -> {DDR through the interconnect's cpu port, UART, sim control}.
    const std::string elf_path = config::firmware_path(s);
    ElfImage image = load_elf(elf_path, d.base, d.size.bytes);
    for (size_t i = 0; i < s.software.dump_symbols.size(); ++i) {
      const std::string& symbol = s.software.dump_symbols[i];
      const std::string key = "software.dump_symbols." + std::to_string(i);
      const auto found = image.symbols.find(symbol);
      std::string problem;
      if (found == image.symbols.end())
        problem = "no symbol '" + symbol + "' in " + elf_path;
      else if (found->second.function || found->second.size == 0)
        problem = "'" + symbol + "' in " + elf_path + " is not a data object with a size";
      else if (found->second.address < d.base ||
               found->second.address + uint64_t{found->second.size} > d.base + d.size.bytes)
        problem = "'" + symbol + "' is not in the DDR";
      if (!problem.empty())
        throw std::runtime_error(s.source.where(key) + ": " + key + ": " + problem);
      dumps_.push_back({symbol, found->second.address - d.base, found->second.size});
    }
    cpu = std::make_unique<CortexA9>("cpu", s.platform.cpu, std::move(image), stats, tracer);
    cpu_bus = std::make_unique<Router>("cpu_bus");
    uart = std::make_unique<Uart>("uart", services_, console);
    const SoftwareConfig::Track& t = s.software.track;
    const uint32_t mapping =
        (s.software.mapping.extract == "sw" ? SIMCTRL_MAPPING_EXTRACT_SW : 0u) |
        (s.software.mapping.correlate == "sw" ? SIMCTRL_MAPPING_CORRELATE_SW : 0u);
    simctrl = std::make_unique<SimControl>(
        "simctrl", services_, mapping,
        std::array<uint32_t, SIMCTRL_PARAMS>{
            static_cast<uint32_t>(t.max_tracks), t.drop_late_frames ? 1u : 0u,
            static_cast<uint32_t>(t.window), static_cast<uint32_t>(t.max_distance),
            static_cast<uint32_t>(t.max_misses), static_cast<uint32_t>(t.min_separation)});
    simctrl->on_report = [this](const SimControl::Report& r) {
      return r.kind == SIMCTRL_REPORT_FEATURES ? take_feature_report(r) : take_track_report(r);
    };
    simctrl->on_frame_done = [this](const SimControl::FrameDone& f) { return take_frame_done(f); };
    // With a vision IP and a firmware, a frame is done when the firmware has processed it.
    if (fast_brief || correlator) {
      pose_column_ = frames.add_time_column("t_pose_ns", true);
      processed_column_ = frames.add_count_column("processed");
      matches_column_ = frames.add_count_column("matches");
    }
    tracemark = std::make_unique<TraceMarker>("tracemark", services_, "cpu");
    gic = std::make_unique<GicLite>("gic", services_);
    // The MPCore's private timers run at PERIPHCLK = CPU clock / 2.
    timer = std::make_unique<GlobalTimer>("global_timer", services_,
                                          Frequency{s.platform.cpu.clock.hz / 2});
    cpu->irq.bind(gic->cpu_irq);
    simctrl->on_exit = [this](int code) { cpu->halt(code); };
    cpu->socket.bind(cpu_bus->target_socket);
    // The DDR window: through the interconnect's cpu port (and a checker).
    if (check) {
      checkers.push_back(std::make_unique<ProtocolChecker>("check_cpu", 8, max_beats,
                                                           ProtocolChecker::Mode::Report, false));
      cpu_bus->initiator_socket.bind(checkers.back()->target_socket);
      bus.attach(checkers.back()->initiator_socket, "cpu");
    } else {
      bus.attach(cpu_bus->initiator_socket, "cpu");
    }
    cpu_bus->map_bound(d.base, d.size.bytes, "ddr");
    // Every device of the memory map: its window, and its interrupts into the
    // GIC; a device the scenario leaves out answers with a decode error.
    for (Device* device : std::initializer_list<Device*>{
             uart.get(), simctrl.get(), tracemark.get(), gic.get(), timer.get(), vdma.get(),
             fast_brief.get(), correlator.get(), dma.get()})
      if (device) attach_device(*device);
    for (const DeviceWindow& w : kDeviceWindows)
      if (!cpu_bus->decode(w.base))
        cpu_bus->reserve(w.base, w.size, w.name, "not enabled in this scenario");
  }

  if (!cpu) {
    // Without a CPU nothing drives the devices' register sockets: each is tied off here.
    for (Device* device : std::initializer_list<Device*>{vdma.get(), dma.get(), fast_brief.get(),
                                                         correlator.get()}) {
      if (!device) continue;
      tie_offs_.push_back(
          std::make_unique<RegisterTieOff>(("no_cpu_" + std::string(device->basename())).c_str()));
      tie_offs_.back()->socket.bind(device->socket);
    }
  }

  for (const TrafficConfig& t : s.traffic) {
    const int port = bus.port_index(t.port);
    traffic.push_back(std::make_unique<TrafficGenerator>(t.name.c_str(), t, s.run.seed, stats,
                                                         tracer, bus.port_bytes(port)));
    attach_master(traffic.back()->socket, t.port, t.name);
  }
}

void Platform::attach_device(Device& device) {
  const DeviceWindow& w = device_window(device.basename());
  cpu_bus->attach(device.socket, w.base, w.size, w.name);
  const int inputs[] = {w.irq, w.irq2};
  const auto& outputs = device.interrupt_outputs();
  for (size_t i = 0; i < outputs.size() && i < 2; ++i) {
    if (inputs[i] == SLAMVP_NO_IRQ) continue;
    outputs[i]->connect([this, input = static_cast<unsigned>(inputs[i])] { gic->raise(input); });
  }
}

std::string Platform::stop_reason() const {
  return cpu && cpu->halted() ? "firmware_exit" : "";
}

void Platform::dump_symbols(const std::filesystem::path& dir) {
  if (dumps_.empty()) return;
  std::filesystem::create_directories(dir);
  // The CPU's memory models keep no data of their own (the cache is a timing
  // model), so the DDR's storage is what the firmware sees.
  const HostMemory& storage = ddr_storage();
  for (const SymbolDump& d : dumps_) {
    std::string bytes(d.size, '\0');
    storage.read(d.offset, bytes.data(), d.size);
    write_text_file(dir / (d.name + ".bin"), bytes);
  }
}

std::string Platform::take_feature_report(const SimControl::Report& r) {
  const std::string what = "feature report for frame " + std::to_string(r.frame) + ": ";
  const uint64_t bytes = uint64_t{r.count} * FAST_BRIEF_RECORD_BYTES;
  if (r.count > 65535) return what + std::to_string(r.count) + " records, more than 65535";
  if (!frames_.has_started(r.frame)) return what + "the camera has not started that frame";
  if (r.address < ddr_base_ || r.address + bytes > ddr_base_ + ddr_size_)
    return what + "the list at " + format_hex(r.address) + " (" + std::to_string(bytes) +
           " bytes) is not inside the DDR";
  std::vector<fast_brief_record> records(r.count);
  if (r.count)
    debug_read(r.address, reinterpret_cast<uint8_t*>(records.data()), static_cast<unsigned>(bytes));
  std::string csv = "x,y,score,descriptor\n";
  static const char* const hex = "0123456789abcdef";
  for (size_t i = 0; i < records.size(); ++i) {
    const fast_brief_record& f = records[i];
    if (f.kind != FAST_BRIEF_KIND_FEATURE)
      return what + "record " + std::to_string(i) + " at " +
             format_hex(r.address + i * FAST_BRIEF_RECORD_BYTES) +
             " is not a feature record (kind " + std::to_string(f.kind) + ")";
    csv += std::to_string(f.x) + "," + std::to_string(f.y) + "," + std::to_string(f.score) + ",";
    for (uint8_t b : f.u.descriptor) {
      csv += hex[b >> 4];
      csv += hex[b & 15];
    }
    csv += "\n";
  }
  // With the IP, frames.csv has the frame's list in memory as the IP's DMA
  // put it there; a list the firmware made itself is in memory when reported.
  if (fast_brief && !frames_.is_set(r.frame, fast_brief->time_column())) {
    frames_.set_count(r.frame, fast_brief->count_column(), r.count);
    frames_.set_time(r.frame, fast_brief->time_column(), r.at);
  }
  if (dump_features_ && !output_dir_.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06u.csv", static_cast<unsigned>(r.frame));
    std::filesystem::create_directories(output_dir_ / "features");
    write_text_file(output_dir_ / "features" / name, csv);
  }
  return {};
}

std::string Platform::take_track_report(const SimControl::Report& r) {
  // Tracks and correlations: 12-byte records each (simctrl/regs.h).
  static_assert(sizeof(simctrl_track) == 12 && sizeof(simctrl_correlation) == 12);
  const bool tracks = r.kind == SIMCTRL_REPORT_TRACKS;
  const std::string what = std::string(tracks ? "track" : "correlation") + " report for frame " +
                           std::to_string(r.frame) + ": ";
  const uint64_t bytes = uint64_t{r.count} * sizeof(simctrl_track);
  if (r.count > 4096) return what + std::to_string(r.count) + " records, more than 4096";
  if (r.address < ddr_base_ || r.address + bytes > ddr_base_ + ddr_size_)
    return what + "the list at " + format_hex(r.address) + " (" + std::to_string(bytes) +
           " bytes) is not inside the DDR";
  std::vector<uint8_t> bytes_read(bytes);
  if (r.count) debug_read(r.address, bytes_read.data(), static_cast<unsigned>(bytes));
  for (uint32_t i = 0; i < r.count; ++i) {
    const uint8_t* p = bytes_read.data() + 12 * i;
    if (tracks) {
      simctrl_track t;
      std::memcpy(&t, p, sizeof t);
      tracks_csv_ += std::to_string(r.frame) + "," + std::to_string(t.track) + "," +
                     std::to_string(t.x) + "," + std::to_string(t.y) + "," +
                     std::to_string(t.distance) + "\n";
    } else {
      simctrl_correlation c;
      std::memcpy(&c, p, sizeof c);
      correlations_csv_ += std::to_string(r.frame) + "," + std::to_string(c.slot) + "," +
                           std::to_string(c.valid ? 1 : 0) + "," + std::to_string(c.distance) +
                           "," + std::to_string(c.x) + "," + std::to_string(c.y) + "\n";
    }
  }
  return {};
}

std::string Platform::take_frame_done(const SimControl::FrameDone& f) {
  if (!frames_.has_started(f.frame))
    return "frame done for frame " + std::to_string(f.frame) + ": the camera has not started it";
  if (pose_column_ < 0) return {};
  frames_.set_count(f.frame, processed_column_, f.processed ? 1 : 0);
  if (!f.processed) return {};
  frames_.set_count(f.frame, matches_column_, f.matches);
  frames_.set_time(f.frame, pose_column_, f.at);
  return {};
}

void Platform::write_dumps(const std::filesystem::path& dir) {
  if (!dump_tracks_) return;
  write_text_file(dir / "tracks.csv", "frame,track,x,y,distance\n" + tracks_csv_);
  write_text_file(dir / "correlations.csv", "frame,slot,valid,distance,x,y\n" + correlations_csv_);
}

void Platform::debug_read(uint64_t address, uint8_t* data, unsigned length) {
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_READ_COMMAND);
  gp.set_address(address - ddr_base_);
  gp.set_data_ptr(data);
  gp.set_data_length(length);
  if (debug_socket->transport_dbg(gp) != length)
    throw std::runtime_error("debug read of " + std::to_string(length) + " bytes at " +
                             format_hex(address) + " failed");
}

HostMemory& Platform::ddr_storage() {
  return ddr3 ? ddr3->storage() : fixed_ddr->storage();
}

void Platform::finish(const sc_core::sc_time& end) {
  camera.finish();
  if (tracemark) tracemark->finish(end);
  if (ddr3) ddr3->finish(end);
  if (fixed_ddr) fixed_ddr->finish_trace(end);
  bus.finish(end);
}

}  // namespace vp
