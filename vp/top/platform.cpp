#include "platform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "vp/camera/synthetic_scene.h"
#include "vp/camera/video_timing.h"
#include "vp/kernel/files.h"
#include "vp/kernel/report.h"
#include "vp/periph/platform_map.h"
#include "vp/periph/simctrl/parameters.h"
#include "vp/periph/simctrl/regs.h"

namespace vp {

namespace {
// Sim control's PLATFORM registers: the camera as the VDMA receives it (its
// grey and depth streams, its intrinsics when known) and the DDR above the
// firmware's own region, for its buffers.
std::array<uint32_t, SIMCTRL_PLATFORMS> platform_information(
    const Scenario& s, bool depth_stream, const std::optional<PinholeIntrinsics>& intrinsics,
    const FrameStoreLayout& store) {
  std::array<uint32_t, SIMCTRL_PLATFORMS> info{};
  info[SIMCTRL_PLATFORM_CAMERA_WIDTH] = static_cast<uint32_t>(s.camera.width);
  info[SIMCTRL_PLATFORM_CAMERA_HEIGHT] = static_cast<uint32_t>(s.camera.height);
  info[SIMCTRL_PLATFORM_CAMERA_FORMAT] = SIMCTRL_FORMAT_GREY8;
  info[SIMCTRL_PLATFORM_CAMERA_FPS_MILLI] =
      static_cast<uint32_t>(std::llround(VideoTiming::from(s.camera).frame_rate() * 1000.0));
  const uint64_t base = uint64_t{SLAMVP_FIRMWARE_BASE} + SLAMVP_FIRMWARE_SIZE;
  const uint64_t ddr_end = s.platform.ddr.base + s.platform.ddr.size.bytes;
  info[SIMCTRL_PLATFORM_BUFFER_BASE] = static_cast<uint32_t>(base);
  const uint64_t buffers_end = store.frames ? store.base : ddr_end;
  info[SIMCTRL_PLATFORM_BUFFER_SIZE] =
      static_cast<uint32_t>(buffers_end > base ? buffers_end - base : 0);
  info[SIMCTRL_PLATFORM_STORE_BASE] = static_cast<uint32_t>(store.base);
  info[SIMCTRL_PLATFORM_STORE_FRAMES] = static_cast<uint32_t>(store.frames);
  info[SIMCTRL_PLATFORM_STORE_LINE_STRIDE] = static_cast<uint32_t>(store.line_stride);
  info[SIMCTRL_PLATFORM_STORE_FRAME_STRIDE] = static_cast<uint32_t>(store.frame_stride);
  if (depth_stream) {
    info[SIMCTRL_PLATFORM_DEPTH_FORMAT] = SIMCTRL_FORMAT_DEPTH16;
    info[SIMCTRL_PLATFORM_DEPTH_PER_METRE] = static_cast<uint32_t>(SyntheticScene::kDepthScale);
  }
  if (intrinsics) {
    put_double(info, SIMCTRL_PLATFORM_FX_LO, intrinsics->fx);
    put_double(info, SIMCTRL_PLATFORM_FY_LO, intrinsics->fy);
    put_double(info, SIMCTRL_PLATFORM_CX_LO, intrinsics->cx);
    put_double(info, SIMCTRL_PLATFORM_CY_LO, intrinsics->cy);
  }
  return info;
}
}  // namespace

namespace {
std::unique_ptr<ImageSource> image_source(const Scenario& s) {
  try {
    auto source = make_image_source(s.camera, std::filesystem::path(s.file).parent_path().string(),
                                    s.run.seed);
    // Depth only where something reads it: the depth VDMA's stream or depth/.
    source->provide_depth(s.run.dump_depth || s.devices.enabled("depth_vdma"));
    return source;
  } catch (const std::exception& e) {
    const std::string key =
        s.camera.source.kind == "synthetic" ? "camera.source" : "camera.source.path";
    throw std::runtime_error(s.source.where(key) + ": " + key + ": " + e.what());
  }
}
}  // namespace

Platform::Platform(sc_core::sc_module_name name, const Scenario& s, StatsRegistry& stats,
                   Tracer& tracer, FrameTable& frames, bool console,
                   const std::filesystem::path& output_dir, Waves* waves)
    : sc_module(name),
      bus("bus", s.platform.bus, s.platform.ddr, stats, tracer, s.run.trace.counter_window),
      truth(output_dir, s.run.dump_depth),
      camera("camera", s.camera, image_source(s), truth, frames, stats, tracer),
      debug_socket("debug_socket"),
      scenario_(s),
      services_{stats, tracer, frames, waves},
      output_dir_(output_dir) {
  for (const BusPortConfig& port : s.platform.bus.ports) masters_on_port_.push_back(port.name);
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
  if (s.camera.delivery == "memory") fill_frame_store(s);

  // The registered components the scenario enables, in their registration order.
  for (const ComponentFactoryEntry& f : component_factories()) {
    const config::ComponentConfig* c = s.devices.find(f.name);
    if (c && c->enabled()) components_.emplace_back(f.name, f.make(*this, *c));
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

  report_fpga(s);
  if (!s.software.firmware.empty()) build_cpu(s, console);
  if (waves && waves->enabled()) {
    camera.attach_waves(*waves);
    bus.attach_waves(*waves);
    for (const std::string& pattern : waves->unmatched_patterns()) {
      const auto& all = s.run.vcd;
      const size_t i =
          static_cast<size_t>(std::find(all.begin(), all.end(), pattern) - all.begin());
      const std::string key = "run.vcd." + std::to_string(i);
      std::string names;
      for (const std::string& n : waves->declared()) {
        if (n.find(".irq") != std::string::npos && n.find("irq0.") == std::string::npos &&
            n.find("irq1.") == std::string::npos)
          continue;  // the GIC's 32 inputs: two of them stand for the rest
        names += (names.empty() ? "" : ", ") + n;
      }
      throw std::runtime_error(s.source.where(key) + ": " + key + ": '" + pattern +
                               "' matches no signal of this platform (" + names + ", ...)");
    }
  }
  if (cpu && s.platform.cpu.gdb_port != 0) {
    try {
      gdb = std::make_unique<GdbServer>(static_cast<uint16_t>(s.platform.cpu.gdb_port), *cpu, bus,
                                        devices(), masters_on_port_);
    } catch (const std::exception& e) {
      throw std::runtime_error(s.source.where("platform.cpu.gdb_port") +
                               ": platform.cpu.gdb_port: " + e.what());
    }
  }

  if (!cpu) {
    for (auto& [component, device] : components_) {
      tie_offs_.push_back(std::make_unique<RegisterTieOff>(("no_cpu_" + component).c_str()));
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

void Platform::fill_frame_store(const Scenario& s) {
  const CameraConfig& cam = s.camera;
  uint64_t frames = s.run.frames;
  const std::optional<uint64_t> available = camera.source_frames();
  if (available && (frames == 0 || *available < frames)) frames = *available;
  std::string problem;
  store_ = frame_store_layout(frames, cam.width, cam.height,
                              uint64_t{SLAMVP_FIRMWARE_BASE} + SLAMVP_FIRMWARE_SIZE,
                              ddr_base_ + ddr_size_, &problem);
  if (!problem.empty())
    throw std::runtime_error(s.source.where("camera.delivery") +
                             ": camera.delivery: memory: " + problem);
  HostMemory& storage = ddr_storage();
  truth.keep_frames(true);  // a bounded number of frames: the store's
  camera.fill_store(frames, [&](uint64_t n, const cv::Mat& grey) {
    for (int y = 0; y < grey.rows; ++y)
      storage.write(store_.address(n) + static_cast<uint64_t>(y) * store_.line_stride - ddr_base_,
                    grey.ptr<uint8_t>(y), static_cast<size_t>(grey.cols));
  });
  mm2s_video_ = std::make_unique<Mm2sVideo>();
  Mm2sVideo& v = *mm2s_video_;
  v.width = static_cast<uint32_t>(cam.width);
  v.height = static_cast<uint32_t>(cam.height);
  v.h_total = static_cast<uint32_t>(cam.h_total);
  v.v_total = static_cast<uint32_t>(cam.v_total);
  v.pixel_clock = cam.pclk_hz;
  v.frame_of = [this](uint32_t address) { return store_.frame_at(address); };
  v.on_start = [this](uint64_t frame, const sc_core::sc_time& t) {
    camera.stream_started(frame, t);
  };
  v.on_end = [this](uint64_t frame, const sc_core::sc_time& t) {
    camera.stream_read_out(frame, t);
  };
}

void Platform::subscribe_to_camera(VideoSink& sink) {
  if (!mm2s_video_) {
    camera.subscribe(sink);
    return;
  }
  // Validated: camera.delivery: memory has the VDMA, built first.
  component<Vdma>("vdma")->subscribe_mm2s(sink);
}

void Platform::attach_master(tlm::tlm_initiator_socket<>& socket, const std::string& port,
                             const std::string& master) {
  masters_on_port_.at(static_cast<size_t>(bus.port_index(port))) = master;
  // With protocol checks, through a checker of the master's side (the
  // interconnect splits long transactions into legal bursts).
  if (!scenario_.run.protocol_checks) {
    bus.attach(socket, port);
    return;
  }
  checkers.push_back(std::make_unique<ProtocolChecker>(
      ("check_" + master).c_str(), port_bytes(port),
      static_cast<unsigned>(scenario_.platform.bus.max_burst_beats), ProtocolChecker::Mode::Report,
      false));
  socket.bind(checkers.back()->target_socket);
  bus.attach(checkers.back()->initiator_socket, port);
}

unsigned Platform::port_bytes(const std::string& port) const {
  return bus.port_bytes(bus.port_index(port));
}

void Platform::report_fpga(const Scenario& s) {
  // metrics.json: each IP's estimate and the device's use (vp/fpga/fpga.h).
  StatsRegistry& stats = services_.stats;
  const std::vector<IpEstimate> ips = estimate_ips(s);
  const FpgaDevice& device = *fpga_device(s.platform.fpga.device);
  FpgaResources used;
  for (const IpEstimate& e : ips) {
    used += e.total;
    const std::string p = "ips." + e.ip + ".resources.";
    const FpgaResources t = e.total;
    stats.value(p + "lut", [t] { return whole(t.lut); });
    stats.value(p + "ff", [t] { return whole(t.ff); });
    stats.value(p + "bram18", [t] { return whole(t.bram18); });
    stats.value(p + "dsp", [t] { return whole(t.dsp); });
    stats.value("ips." + e.ip + ".fmax_MHz", [f = e.fmax_hz] { return f / 1e6; });
  }
  stats.value("fpga.device",
              [name = std::string(device.name)]() -> nlohmann::json { return name; });
  const std::pair<const char*, std::pair<double, uint64_t>> kinds[] = {
      {"lut", {used.lut, device.lut}},
      {"ff", {used.ff, device.ff}},
      {"bram18", {used.bram18, device.bram18}},
      {"dsp", {used.dsp, device.dsp}}};
  for (const auto& [kind, figures] : kinds) {
    const uint64_t n = whole(figures.first), available = figures.second;
    stats.value(std::string("fpga.") + kind + ".used", [n] { return n; });
    stats.value(std::string("fpga.") + kind + ".available", [available] { return available; });
  }
  const std::string overfit = fpga_overfit(ips, device);
  if (!overfit.empty())  // allowed by platform.fpga.allow_overfit (else the scenario was refused)
    report_warning("slamvp/fpga", overfit.substr(0, overfit.rfind("; platform.fpga")));
}

GdbServer::DeviceList Platform::devices() const {
  GdbServer::DeviceList list;
  if (cpu) {
    for (Device* d : std::initializer_list<Device*>{uart.get(), simctrl.get(), tracemark.get(),
                                                    gic.get(), timer.get()})
      list.emplace_back(d->basename(), d);
  }
  for (const auto& [component, device] : components_) list.emplace_back(component, device.get());
  return list;
}

Device* Platform::device(const std::string& name) const {
  for (const auto& [n, d] : components_)
    if (n == name) return d.get();
  return nullptr;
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

void Platform::build_cpu(const Scenario& s, bool console) {
  {
    const DdrConfig& d = s.platform.ddr;
    const bool check = s.run.protocol_checks;
    const unsigned max_beats = static_cast<unsigned>(s.platform.bus.max_burst_beats);
    // CPU -> decoder -> {DDR through the interconnect's cpu port, UART, sim control}.
    const std::string elf_path = config::firmware_path(s);
    ElfImage image = load_elf(elf_path, d.base, d.size.bytes);
    const bool reports_poses =
        std::find(image.needs.begin(), image.needs.end(), kReportsPoses) != image.needs.end();
    for (size_t i = 0; i < s.software.dump_symbols.size(); ++i) {
      const std::string& symbol = s.software.dump_symbols[i];
      const std::string key = "software.dump_symbols." + std::to_string(i);
      // Checked at load (Scenario::validate); here only as a guard.
      const std::string problem =
          dump_symbol_problem(image, symbol, elf_path, d.base, d.size.bytes);
      if (!problem.empty())
        throw std::runtime_error(s.source.where(key) + ": " + key + ": " + problem);
      const ElfSymbol& found = image.symbols.at(symbol);
      dumps_.push_back({symbol, found.address - d.base, found.size});
    }
    cpu = std::make_unique<CortexA9>("cpu", s.platform.cpu, std::move(image), services_.stats,
                                     services_.tracer);
    cpu_bus = std::make_unique<Router>("cpu_bus");
    uart = std::make_unique<Uart>("uart", services_, console);
    uint32_t mapping = 0;  // sim control's MAPPING: the stages the CPU runs
    for (const ComponentSection& c : component_sections())
      for (const SoftwareStage& stage : c.stages)
        if (s.software.mapping.sw(stage.name)) mapping |= stage.sw_bit;
    simctrl = std::make_unique<SimControl>(
        "simctrl", services_, mapping, simctrl_parameters(s),
        platform_information(s, device("depth_vdma") != nullptr, camera.intrinsics(), store_));
    // With a vision IP and a firmware, a frame is done when the firmware has processed it.
    FirmwareReports::Options report_options;
    report_options.dump_matches = s.run.dump_matches;
    report_options.cpu_hz = s.platform.cpu.clock.hz;
    report_options.poses = reports_poses;
    report_options.truth = &truth;
    truth.keep_frames(reports_poses);
    reports_ = std::make_unique<FirmwareReports>(
        services_.frames, services_.stats, ddr_base_, ddr_size_,
        [this](uint64_t address, uint8_t* data, unsigned length) {
          debug_read(address, data, length);
        },
        [this](const std::string& name) -> const Device* { return device(name); },
        s.run.dump_features, s.run.dump_tracks, report_options, output_dir_);
    simctrl->on_report = [this](const SimControl::Report& r) { return reports_->take_report(r); };
    simctrl->on_frame_done = [this](const SimControl::FrameDone& f) {
      return reports_->take_frame_done(f);
    };
    simctrl->on_stage = [this](const SimControl::Stage& st) { return reports_->take_stage(st); };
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
    masters_on_port_.at(static_cast<size_t>(bus.port_index("cpu"))) = "cpu";
    cpu_bus->map_bound(d.base, d.size.bytes, "ddr");
    // Every device of the memory map: its window, and its interrupts into the
    // GIC; a device the scenario leaves out answers with a decode error.
    for (Device* device : std::initializer_list<Device*>{uart.get(), simctrl.get(), tracemark.get(),
                                                         gic.get(), timer.get()})
      attach_device(*device);
    for (auto& [component, device] : components_) attach_device(*device);
    for (const DeviceWindow& w : kDeviceWindows)
      if (!cpu_bus->decode(w.base))
        cpu_bus->reserve(w.base, w.size, w.name, "not enabled in this scenario");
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

void Platform::finish_dumps() {
  if (reports_) reports_->finish_dumps();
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
  if (gdb) gdb->run_ended("the run ended " + time_text(end) + " before the firmware's exit");
  camera.finish();
  if (reports_) reports_->finish_trajectory();
  if (tracemark) tracemark->finish(end);
  if (ddr3) ddr3->finish(end);
  if (fixed_ddr) fixed_ddr->finish_trace(end);
  bus.finish(end);
}

}  // namespace vp
