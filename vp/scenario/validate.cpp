// The scenario's cross-key rules (a traffic region must lie in DDR, a frame
// rate must fit the video timing, one master per bus port, ...), then each
// enabled component's own. Each problem is a line in the loader's format,
// located at the key that has to change.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "components.h"
#include "scenario.h"
#include "vp/camera/frame_store.h"
#include "vp/camera/standard_timing.h"
#include "vp/config/address_range.h"
#include "vp/cpu/elf_image.h"
#include "vp/periph/memory_map.h"

namespace vp {

using config::Problems;

namespace {

bool is_identifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

// The firmware's needs (ElfImage::needs: "DEVICE" or "DEVICE STAGE=hw|sw")
// against the platform the scenario builds: a device it needs must be
// enabled, for the software.mapping it runs with.
void check_firmware_needs(const Scenario& s, const ElfImage& image, const std::string& path,
                          Problems& p) {
  const std::map<std::string, std::string>& mapping = s.software.mapping.stages;
  for (const std::string& need : image.needs) {
    if (need == kReportsPoses || need == kSendsStoredFrames) continue;  // declarations
    const size_t space = need.find(' ');
    const std::string device = need.substr(0, space);
    std::string stage, value;
    if (space != std::string::npos) {
      const std::string condition = need.substr(space + 1);
      const size_t equals = condition.find('=');
      stage = condition.substr(0, equals);
      value = equals == std::string::npos ? "" : condition.substr(equals + 1);
      if (!mapping.count(stage) || (value != "hw" && value != "sw")) {
        p.add("software.firmware",
              path + " needs '" + need + "': not a software.mapping stage with hw or sw");
        continue;
      }
      if (mapping.at(stage) != value) continue;  // needed for the other mapping only
    }
    const ComponentSection* section = nullptr;
    for (const ComponentSection& c : component_sections())
      if (device == c.name) section = &c;
    if (!section) {
      p.add("software.firmware",
            path + " needs the device '" + device + "', which this platform does not have");
      continue;
    }
    if (s.devices.enabled(device)) continue;
    const std::string enabled_key = std::string(section->parent) + "." + device + ".enabled";
    const std::string firmware = s.software.firmware;
    if (stage.empty()) {
      p.add("software.firmware",
            firmware + " needs the " + device + " device, but " + enabled_key + " is false");
    } else {
      p.add("software.mapping." + stage, value + " runs firmware " + firmware + " on the " +
                                             device + " device, but " + enabled_key + " is false");
    }
  }
}

}  // namespace

std::string config::firmware_path(const Scenario& s) {
  const std::string& f = s.software.firmware;
  if (f.empty()) return {};
  namespace fs = std::filesystem;
  const bool is_path =
      f.find('/') != std::string::npos || (f.size() > 4 && f.compare(f.size() - 4, 4, ".elf") == 0);
  if (!is_path) return (fs::path(SLAMVP_FIRMWARE_DIR) / (f + ".elf")).string();
  const fs::path p(f);
  return (p.is_absolute() ? p : fs::absolute(fs::path(s.file)).parent_path() / p)
      .lexically_normal()
      .string();
}

std::vector<std::string> Scenario::derive() {
  Problems p(source);

  // The camera's video timing (vp/camera/README.md, "Video timing"): keys the
  // scenario gives win; the rest come from the preset or the CVT-RB rule.
  CameraConfig& cam = camera;
  const bool has_width = source.has("camera.width"), has_height = source.has("camera.height");
  const bool has_h_total = source.has("camera.h_total"), has_v_total = source.has("camera.v_total");
  const bool has_pclk = source.has("camera.pclk_hz");
  std::string rule = cam.timing;
  if (rule == "auto") {
    const StandardTiming* same_size = standard_timing_for_size(cam.width, cam.height);
    if (has_h_total && has_v_total && has_pclk) {
      rule = "custom";
    } else if (same_size && !has_h_total && !has_v_total) {
      rule = same_size->name;
    } else {
      rule = "cvt_rb";
    }
  }
  if (const StandardTiming* preset = find_standard_timing(rule)) {
    auto fixed = [&](const char* key, bool given, uint64_t& value, uint64_t preset_value) {
      if (given && value != preset_value) {
        p.add(std::string("camera.") + key,
              std::to_string(value) + " is not the " + std::to_string(preset_value) +
                  " of camera.timing " + preset->name + " (" + preset->standard +
                  "); leave it out, or choose camera.timing cvt_rb or custom");
      }
      value = preset_value;
    };
    fixed("width", has_width, cam.width, preset->width);
    fixed("height", has_height, cam.height, preset->height);
    fixed("h_total", has_h_total, cam.h_total, preset->h_total);
    fixed("v_total", has_v_total, cam.v_total, preset->v_total);
    if (!has_pclk) cam.pclk_hz.hz = preset->pclk_hz;  // another clock is allowed (720p30)
  } else if (rule == "cvt_rb") {
    const double refresh_hz = cam.fps > 0 ? cam.fps : 60.0;
    const DerivedTiming d =
        cvt_reduced_blanking(cam.width, cam.height, refresh_hz, cam.fps > 0,
                             has_h_total ? cam.h_total : 0, has_v_total ? cam.v_total : 0);
    cam.h_total = d.h_total;
    cam.v_total = d.v_total;
    if (!has_pclk) {
      cam.pclk_hz.hz = d.pclk_hz;
      constexpr uint64_t kMaxPixelClockHz = 1000000000;  // camera.pclk_hz's range
      if (d.pclk_hz > kMaxPixelClockHz) {
        p.add("camera.timing", "CVT reduced blanking for " + std::to_string(cam.width) + "x" +
                                   std::to_string(cam.height) + " at " + format_real(refresh_hz) +
                                   " Hz needs a " +
                                   format_real(static_cast<double>(d.pclk_hz) / 1e6) +
                                   " MHz pixel clock, above the 1000 MHz limit; lower "
                                   "camera.fps or give camera.pclk_hz");
      }
    }
  }
  cam.timing = rule;
  return p.take();
}

std::vector<std::string> Scenario::validate() const {
  const Scenario& s = *this;
  Problems p(s.source);

  validate_software(s, p);

  const CameraSourceConfig::Intrinsics& k = s.camera.source.intrinsics;
  if (k.given() && (k.fx <= 0 || k.fy <= 0))
    p.add("camera.source.intrinsics", "fx and fy must both be given and positive (fx " +
                                          format_real(k.fx) + ", fy " + format_real(k.fy) + ")");

  // The enabled IPs in the device's programmable logic, each at a clock its fmax allows.
  const std::vector<IpEstimate> ips = estimate_ips(s);
  if (const FpgaDevice* device = fpga_device(s.platform.fpga.device);
      device && !s.platform.fpga.allow_overfit) {
    const std::string problem = fpga_overfit(ips, *device);
    if (!problem.empty()) p.add("platform.fpga.device", problem);
  }
  for (const IpEstimate& e : ips) {
    if (e.own_fmax_check || e.clock_hz <= e.fmax_hz) continue;
    p.add(e.clock_key, format_frequency(Frequency{static_cast<uint64_t>(e.clock_hz)}) +
                           " is above " + e.ip + "'s fmax " +
                           format_frequency(Frequency{static_cast<uint64_t>(e.fmax_hz)}) + " (" +
                           e.fmax_basis + ")");
  }

  if (s.platform.cpu.gdb_port != 0 && s.software.firmware.empty())
    p.add("platform.cpu.gdb_port",
          "a debugger needs a CPU, and there is none without software.firmware");

  bool firmware_file = false;
  if (!s.software.firmware.empty()) {
    const std::string path = config::firmware_path(s);
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
      p.add("software.firmware",
            "firmware '" + s.software.firmware + "' not found (looked for " + path + ")");
    } else if (!std::filesystem::is_regular_file(status)) {
      p.add("software.firmware",
            "firmware '" + s.software.firmware + "' (" + path + ") is " +
                (std::filesystem::is_directory(status) ? "a directory" : "not a regular file"));
    } else {
      firmware_file = true;
    }
  }

  const CameraSourceConfig& images = s.camera.source;
  if (images.kind != "synthetic" && images.path.empty()) {
    p.add("camera.source.kind",
          "the " + images.kind + " source needs camera.source.path (the folder or data-set root)");
  } else if (images.kind != "synthetic") {
    // Checked before anything is simulated; the files inside are read as
    // the frames are needed.
    namespace fs = std::filesystem;
    const fs::path root =
        source_root(images, fs::absolute(fs::path(s.file)).parent_path().string());
    const std::string index = source_index(images.kind);
    std::error_code ec;
    if (!fs::exists(root, ec)) {
      p.add("camera.source.path",
            "folder '" + images.path + "' not found (looked for " + root.string() + ")");
    } else if (!fs::is_directory(root, ec)) {
      p.add("camera.source.path",
            "'" + images.path + "' is not a folder (" + root.string() + " is a file)");
    } else if (!index.empty() && !fs::exists(root / index, ec)) {
      p.add("camera.source.path", "'" + images.path + "' is not a " + images.kind +
                                      " data set: it has no " + index + " (looked for " +
                                      (root / index).string() + ")");
    }
  }

  // The cache's geometry: power-of-two sizes, at least one set.
  const CacheConfig& cache = s.platform.cpu.cache;
  auto power_of_two = [](uint64_t v) { return v != 0 && (v & (v - 1)) == 0; };
  if (!power_of_two(cache.size.bytes))
    p.add("platform.cpu.cache.size", format_byte_size(cache.size) + " is not a power of two");
  if (!power_of_two(cache.ways))
    p.add("platform.cpu.cache.ways", std::to_string(cache.ways) + " is not a power of two");
  if (!power_of_two(cache.line.bytes))
    p.add("platform.cpu.cache.line", format_byte_size(cache.line) + " is not a power of two");
  if (cache.ways * cache.line.bytes > cache.size.bytes) {
    p.add("platform.cpu.cache.ways", std::to_string(cache.ways) + " ways of " +
                                         format_byte_size(cache.line) + " lines do not fit in " +
                                         format_byte_size(cache.size));
  }

  // No camera: nothing may wait for its frames.
  if (!s.camera.enabled) {
    if (s.run.frames > 0)
      p.add("camera.enabled", "false, but run.frames asks for " + std::to_string(s.run.frames) +
                                  " frames; set run.frames: 0 and end the run by run.sim_time "
                                  "or the firmware's exit");
    if (s.camera.delivery == "memory")
      p.add("camera.enabled", "false, but camera.delivery: memory streams the camera's frames");
    for (const ComponentSection& c : component_sections())
      if (c.takes_camera_stream && s.devices.enabled(c.name))
        p.add("camera.enabled",
              std::string("false, but ") + c.name + " is enabled and takes the camera's stream");
  }

  // Run limits: something must end the run (a data set ends it when it runs out).
  if (s.run.frames == 0 && s.run.sim_time.ps == 0 && s.camera.source.kind == "synthetic") {
    p.add("run.frames", "nothing would end the run: set run.frames or run.sim_time above 0");
  }

  // Video timing.
  const CameraConfig& cam = s.camera;
  if (cam.delivery == "memory") {
    // The frames go into DDR before the run and the VDMA's read channel streams them.
    if (!s.devices.enabled("vdma"))
      p.add("camera.delivery",
            "memory needs platform.vdma (its read channel streams the stored frames)");
    if (s.devices.enabled("depth_vdma"))
      p.add("camera.delivery",
            "memory streams the grey images only; platform.depth_vdma needs camera.delivery: "
            "sensor");
    if (s.software.firmware.empty())
      p.add("camera.delivery", "memory needs a software.firmware that sends the stored frames");
    if (s.run.frames == 0 && s.camera.source.kind == "synthetic")
      p.add("camera.delivery", "memory needs run.frames: the frames to put in memory");
    std::string problem;
    frame_store_layout(s.run.frames, cam.width, cam.height,
                       uint64_t{SLAMVP_FIRMWARE_BASE} + SLAMVP_FIRMWARE_SIZE,
                       s.platform.ddr.base + s.platform.ddr.size.bytes, &problem);
    if (!problem.empty()) p.add("camera.delivery", "memory: " + problem);
  }
  if (cam.width > cam.h_total) {
    p.add("camera.h_total",
          std::to_string(cam.h_total) + " is less than camera.width " + std::to_string(cam.width));
  }
  if (cam.height > cam.v_total) {
    p.add("camera.v_total", std::to_string(cam.v_total) + " is less than camera.height " +
                                std::to_string(cam.height));
  }
  constexpr long double kMaxFrameClocks = 4611686018427387904.0L;  // 2^62: pixel edges stay exact
  if (cam.fps > 0 && static_cast<long double>(cam.pclk_hz.hz) / cam.fps > kMaxFrameClocks) {
    p.add("camera.fps",
          format_real(cam.fps) + " fps makes a frame longer than 2^62 pixel clocks (" +
              format_real(
                  static_cast<double>(kMaxFrameClocks / static_cast<long double>(cam.pclk_hz.hz))) +
              " s); at least " +
              format_real(
                  static_cast<double>(static_cast<long double>(cam.pclk_hz.hz) / kMaxFrameClocks)) +
              " fps");
  } else if (cam.fps > 0) {
    const long double frame_clocks =
        std::llround(static_cast<long double>(cam.pclk_hz.hz) / cam.fps);
    const long double timing_clocks = static_cast<long double>(cam.h_total) * cam.v_total;
    if (frame_clocks < timing_clocks) {
      const double max_fps =
          static_cast<double>(static_cast<long double>(cam.pclk_hz.hz) / timing_clocks);
      p.add("camera.fps", format_real(cam.fps) + " fps leaves " +
                              std::to_string(static_cast<long long>(frame_clocks)) +
                              " pixel clocks per frame, fewer than h_total x v_total = " +
                              std::to_string(static_cast<long long>(timing_clocks)) + " (at most " +
                              format_real(std::floor(max_fps * 1000) / 1000) + " fps)");
    }
  }

  // The DDR lives in a 32-bit physical address space.
  const DdrConfig& ddr = s.platform.ddr;
  const AddressRange ddr_range{ddr.base, ddr.size.bytes};
  if (!ddr_range.ends_by(1ull << 32)) {
    p.add(ddr.base >= (1ull << 32) ? "platform.ddr.base" : "platform.ddr.size",
          "DDR " + ddr_range.text() + " ends beyond the 32-bit address space");
  }
  // The firmware: a loadable ARM executable for this DDR, with every symbol
  // to dump (known before simulating, so bad input, not a failed run).
  if (firmware_file && ddr_range.ends_by(1ull << 32)) {
    const std::string path = config::firmware_path(s);
    try {
      const ElfImage image = load_elf(path, ddr.base, ddr.size.bytes);
      check_firmware_needs(s, image, path, p);
      if (cam.delivery == "memory" && std::find(image.needs.begin(), image.needs.end(),
                                                kSendsStoredFrames) == image.needs.end())
        p.add("camera.delivery", "memory: firmware " + s.software.firmware +
                                     " does not send stored frames (SLAMVP_SENDS_STORED_FRAMES): "
                                     "it waits for a live camera");
      for (size_t i = 0; i < s.software.dump_symbols.size(); ++i) {
        const std::string problem =
            dump_symbol_problem(image, s.software.dump_symbols[i], path, ddr.base, ddr.size.bytes);
        if (!problem.empty()) p.add("software.dump_symbols." + std::to_string(i), problem);
      }
    } catch (const std::runtime_error& e) {
      p.add("software.firmware", e.what());
    }
  }
  if (ddr.width_bits % 8 != 0 || (ddr.width_bits & (ddr.width_bits - 1)) != 0) {
    p.add("platform.ddr.width_bits",
          std::to_string(ddr.width_bits) + " is not a power of two of whole bytes");
  }
  for (size_t i = 0; i < ddr.preload.size(); ++i) {
    const auto& pre = ddr.preload[i];
    const std::string path = "platform.ddr.preload." + std::to_string(i);
    if (pre.file.empty()) continue;  // already reported as missing
    std::error_code ec;
    const uint64_t bytes = std::filesystem::file_size(pre.file, ec);
    if (ec) continue;
    if (!AddressRange{pre.address, bytes}.inside(ddr_range)) {
      p.add(path + ".address", "the file's " + std::to_string(bytes) + " bytes at " +
                                   format_hex(pre.address) + " do not fit in DDR " +
                                   ddr_range.text());
    }
  }

  // DDR controller ports and bus ports.
  std::set<std::string> ddr_ports;
  for (size_t i = 0; i < ddr.ports.size(); ++i) {
    if (!ddr.ports[i].name.empty() && !ddr_ports.insert(ddr.ports[i].name).second) {
      p.add("platform.ddr.ports." + std::to_string(i) + ".name",
            "another DDR port is already named '" + ddr.ports[i].name + "'");
    }
  }
  if (ddr.model == "ddr3" && ddr.ports.empty())
    p.add("platform.ddr.ports", "the ddr3 model needs at least one port");
  if (ddr.timing.burst_length % 2 != 0) {
    p.add("platform.ddr.timing.burst_length", "must be even (two transfers per clock)");
  }
  std::set<std::string> bus_ports;
  const BusConfig& bus = s.platform.bus;
  for (size_t i = 0; i < bus.ports.size(); ++i) {
    const BusPortConfig& bp = bus.ports[i];
    const std::string path = "platform.bus.ports." + std::to_string(i);
    if (!bp.name.empty() && !bus_ports.insert(bp.name).second) {
      p.add(path + ".name", "another bus port is already named '" + bp.name + "'");
    }
    if (bp.width_bits % 8 != 0 || (bp.width_bits & (bp.width_bits - 1)) != 0) {
      p.add(path + ".width_bits",
            std::to_string(bp.width_bits) + " is not a power of two of whole bytes");
    }
    if (ddr.model == "ddr3" && !ddr_ports.count(bp.ddr_port)) {
      p.add(path + ".ddr_port", "no DDR port is named '" + bp.ddr_port + "'");
    }
  }

  // Traffic generators, and the other masters (one per port).
  std::set<std::string> names;
  std::map<std::string, std::string> port_user;
  // The registered components' masters, then their own rules.
  for (const ComponentSection& c : component_sections()) {
    if (!c.bus_port || !s.devices.enabled(c.name)) continue;
    const std::string port = c.bus_port(*s.devices.find(c.name));
    const std::string key = std::string(c.parent) + "." + c.name + ".port";
    if (!bus_ports.count(port))
      p.add(key, "no bus port is named '" + port + "'");
    else if (port_user.count(port))
      p.add(key, "bus port '" + port + "' already has a master ('" + port_user[port] +
                     "'): one master per port");
    else
      port_user[port] = c.name;
    names.insert(c.name);  // its name in bus.masters
  }
  for (const ComponentSection& c : component_sections())
    if (c.validate && s.devices.enabled(c.name)) c.validate(s, p);
  if (!s.software.firmware.empty() && s.platform.cpu.memory_model == "cache") {
    if (port_user.count("cpu"))
      p.add("platform.cpu.memory_model", "bus port 'cpu' already has a master ('" +
                                             port_user["cpu"] + "'): one master per port");
    port_user["cpu"] = "cpu";
    names.insert("cpu");
  }
  for (size_t i = 0; i < s.traffic.size(); ++i) {
    const TrafficConfig& t = s.traffic[i];
    const std::string path = "traffic." + std::to_string(i);
    if (!t.name.empty()) {
      if (!is_identifier(t.name)) {
        p.add(path + ".name", "'" + t.name + "' is not a name of letters, digits and '_'");
      } else if (!names.insert(t.name).second) {
        p.add(path + ".name", "another master is already named '" + t.name + "'");
      }
    }
    if (!bus_ports.count(t.port)) {
      p.add(path + ".port", "no bus port is named '" + t.port + "'");
    } else if (port_user.count(t.port)) {
      p.add(path + ".port", "bus port '" + t.port + "' already has a master ('" +
                                port_user[t.port] + "'): one master per port");
    } else {
      port_user[t.port] = t.name;
    }
    if (t.on.ps != 0 && t.off.ps == 0)
      p.add(path + ".off", "bursty traffic needs both on and off above 0 s");
    if (t.burst_bytes.bytes > t.size.bytes) {
      p.add(path + ".burst_bytes", format_byte_size(t.burst_bytes) +
                                       " is larger than the region size " +
                                       format_byte_size(t.size));
    }
    if (t.pattern == "strided" && t.stride.bytes == 0) {
      p.add(path + ".stride", "the strided pattern needs a stride above 0");
    }
    const AddressRange region{t.base, t.size.bytes};
    if (!region.inside(ddr_range)) {
      // The base is at fault when it lies outside the DDR, else the size.
      const bool base_inside = AddressRange{t.base, 1}.inside(ddr_range);
      p.add(path + (base_inside ? ".size" : ".base"),
            "region " + region.text() + " is not inside DDR " + ddr_range.text());
    }
    if (t.stop.ps != 0 && t.stop.ps <= t.start.ps) {
      p.add(path + ".stop",
            format_duration(t.stop) + " is not after start " + format_duration(t.start));
    }
  }
  return p.take();
}

}  // namespace vp
