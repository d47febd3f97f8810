#include "gdb_server.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "vp/config/units.h"
#include "vp/kernel/report.h"
#include "vp/periph/platform_map.h"

namespace vp {

namespace {

// gdb's numbering, from the target description below.
constexpr unsigned kCpsr = 16;    // after r0-r15
constexpr unsigned kFirstD = 17;  // d0-d31
constexpr unsigned kFpscr = 49;   // after d31
constexpr unsigned kRegisters = 50;

const char kTargetXml[] = R"(<?xml version="1.0"?>
<!DOCTYPE target SYSTEM "gdb-target.dtd">
<target version="1.0">
  <architecture>arm</architecture>
  <feature name="org.gnu.gdb.arm.core">
    <reg name="r0" bitsize="32" regnum="0" type="uint32" group="general"/>
    <reg name="r1" bitsize="32" type="uint32" group="general"/>
    <reg name="r2" bitsize="32" type="uint32" group="general"/>
    <reg name="r3" bitsize="32" type="uint32" group="general"/>
    <reg name="r4" bitsize="32" type="uint32" group="general"/>
    <reg name="r5" bitsize="32" type="uint32" group="general"/>
    <reg name="r6" bitsize="32" type="uint32" group="general"/>
    <reg name="r7" bitsize="32" type="uint32" group="general"/>
    <reg name="r8" bitsize="32" type="uint32" group="general"/>
    <reg name="r9" bitsize="32" type="uint32" group="general"/>
    <reg name="r10" bitsize="32" type="uint32" group="general"/>
    <reg name="r11" bitsize="32" type="uint32" group="general"/>
    <reg name="r12" bitsize="32" type="uint32" group="general"/>
    <reg name="sp" bitsize="32" type="data_ptr" group="general"/>
    <reg name="lr" bitsize="32" type="uint32" group="general"/>
    <reg name="pc" bitsize="32" type="code_ptr" group="general"/>
    <reg name="cpsr" bitsize="32" regnum="16" type="uint32" group="general"/>
  </feature>
  <feature name="org.gnu.gdb.arm.vfp">
)"
                          R"(%VFP%)"
                          R"(    <reg name="fpscr" bitsize="32" type="int" group="float"/>
  </feature>
  <feature name="org.gnu.gdb.arm.neon"/>
</target>
)";

std::string target_description() {
  std::string vfp;
  for (unsigned d = 0; d < 32; ++d)
    vfp += "    <reg name=\"d" + std::to_string(d) +
           "\" bitsize=\"64\" type=\"ieee_double\" group=\"float\"/>\n";
  std::string xml = kTargetXml;
  xml.replace(xml.find("%VFP%"), 5, vfp);
  return xml;
}

void put_le(uint8_t* out, uint64_t value, unsigned bytes) {
  for (unsigned i = 0; i < bytes; ++i) out[i] = static_cast<uint8_t>(value >> (8 * i));
}

uint64_t get_le(const uint8_t* in, unsigned bytes) {
  uint64_t v = 0;
  for (unsigned i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(in[i]) << (8 * i);
  return v;
}

const char* kMonitorHelp =
    "slamvp monitor commands:\n"
    "  reg DEVICE.REGISTER[INDEX]  a device register, read without side effects\n"
    "  regs DEVICE                 every register of a device\n"
    "  devices                     the devices, their windows and interrupts\n"
    "  time                        the CPU's simulated time and instruction count\n";

}  // namespace

GdbServer::GdbServer(uint16_t port, CortexA9& cpu, Interconnect& bus, DeviceList devices,
                     std::vector<std::string> port_masters)
    : cpu_(cpu),
      bus_(bus),
      devices_(std::move(devices)),
      port_masters_(std::move(port_masters)),
      connection_(port),
      stub_(*this, connection_) {
  cpu_.stop_at_start();
  cpu_.on_debug_stop = [this](CortexA9::DebugStop why, uint32_t) { stopped(why); };
  cpu_.watch_filter = [this](uint64_t address, unsigned size, bool write) {
    const Watch* w = match(address, size, write);
    if (w && !hit_)
      hit_ = std::make_unique<Hit>(Hit{w->kind, std::max(address, w->address), std::string()});
    return w != nullptr;
  };
  connection_.on_interrupt = [this] { cpu_.request_stop_from_host(); };
  bus_.on_response = [this](int on_port, const tlm::tlm_generic_payload& gp) {
    on_bus_response(on_port, gp);
  };
}

GdbServer::~GdbServer() {
  bus_.on_response = nullptr;
}

void GdbServer::stopped(CortexA9::DebugStop why) {
  if (!connection_.connected()) {
    std::fprintf(stderr,
                 "slamvp: gdb: waiting for a debugger on 127.0.0.1:%u "
                 "(gdb-multiarch FIRMWARE.elf -ex 'target remote :%u')\n",
                 port(), port());
    connection_.accept(cancelled);
  }
  GdbStop stop;
  switch (why) {
    case CortexA9::DebugStop::Breakpoint:
      stop.software_breakpoint = true;
      break;
    case CortexA9::DebugStop::Interrupt:
      stop.signal = 2;  // SIGINT: gdb's Ctrl-C
      break;
    case CortexA9::DebugStop::Watch:
      if (hit_) {
        stop.kind = GdbStop::Kind::Watch;
        stop.watch = hit_->kind;
        stop.address = hit_->address;
        stop.message = hit_->message;
      }
      break;
    case CortexA9::DebugStop::Start:
    case CortexA9::DebugStop::Step:
      break;
  }
  hit_.reset();
  switch (stub_.stopped(stop)) {
    case GdbStub::Resume::Continue:
      break;
    case GdbStub::Resume::Step:
      cpu_.request_step();
      break;
    case GdbStub::Resume::Detach:
      detach();
      break;
    case GdbStub::Resume::Kill:
      report_error("slamvp/gdb", "the debugger killed the run " + time_text(cpu_.debug_time()));
  }
}

void GdbServer::detach() {
  for (uint64_t b : breakpoints_) cpu_.remove_breakpoint(static_cast<uint32_t>(b));
  breakpoints_.clear();
  watches_.clear();
  cpu_.set_watching(false);
}

void GdbServer::run_ended(const std::string& why) {
  GdbStop stop;
  if (cpu_.halted()) {
    stop.kind = GdbStop::Kind::Exited;
    stop.exit_code = cpu_.exit_code();
  } else {
    stop.kind = GdbStop::Kind::Terminated;
    stop.signal = 15;  // SIGTERM: the platform ended the run
    stop.message = "slamvp: " + why + "\n";
  }
  stub_.ended(stop);
}

const GdbServer::Watch* GdbServer::match(uint64_t address, uint64_t size, bool write) const {
  for (const Watch& w : watches_) {
    const bool kind = w.kind == WatchKind::Access || (w.kind == WatchKind::Write) == write;
    if (kind && address < w.address + w.length && w.address < address + size) return &w;
  }
  return nullptr;
}

void GdbServer::on_bus_response(int port, const tlm::tlm_generic_payload& gp) {
  // The CPU's own accesses are watched in the ISS (its port carries only
  // cache line transfers, whose data the ISS has already moved).
  if (watches_.empty() || hit_ || port_masters_.at(static_cast<size_t>(port)) == "cpu") return;
  if (gp.is_response_error()) return;
  const Watch* w = match(gp.get_address(), gp.get_data_length(), gp.is_write());
  if (!w) return;
  std::ostringstream msg;
  msg << "slamvp: " << port_masters_[static_cast<size_t>(port)] << " "
      << (gp.is_write() ? "wrote " : "read ") << gp.get_data_length() << " bytes at "
      << format_hex(gp.get_address()) << " " << time_text(sc_core::sc_time_stamp()) << "\n";
  hit_ = std::make_unique<Hit>(
      Hit{w->kind, std::max<uint64_t>(gp.get_address(), w->address), msg.str()});
  cpu_.request_stop(CortexA9::DebugStop::Watch);
}

std::string GdbServer::target_xml() const {
  static const std::string xml = target_description();
  return xml;
}

unsigned GdbServer::register_count() const {
  return kRegisters;
}

unsigned GdbServer::register_bytes(unsigned n) const {
  return n >= kFirstD && n < kFpscr ? 8 : 4;
}

void GdbServer::read_register(unsigned n, uint8_t* out) {
  if (n <= kCpsr)
    put_le(out, cpu_.read_register(n), 4);
  else if (n < kFpscr)
    put_le(out, cpu_.read_vfp(n - kFirstD), 8);
  else
    put_le(out, cpu_.read_fpscr(), 4);
}

void GdbServer::write_register(unsigned n, const uint8_t* in) {
  if (n <= kCpsr)
    cpu_.write_register(n, static_cast<uint32_t>(get_le(in, 4)));
  else if (n < kFpscr)
    cpu_.write_vfp(n - kFirstD, get_le(in, 8));
  else
    cpu_.write_fpscr(static_cast<uint32_t>(get_le(in, 4)));
}

bool GdbServer::read_memory(uint64_t address, uint8_t* out, size_t length) {
  return cpu_.debug_access(false, address, out, static_cast<unsigned>(length)) == length;
}

bool GdbServer::write_memory(uint64_t address, const uint8_t* in, size_t length) {
  std::vector<uint8_t> bytes(in, in + length);
  return cpu_.debug_access(true, address, bytes.data(), static_cast<unsigned>(length)) == length;
}

bool GdbServer::set_breakpoint(uint64_t address, bool on) {
  const auto it = std::find(breakpoints_.begin(), breakpoints_.end(), address);
  if (on) {
    if (it == breakpoints_.end()) breakpoints_.push_back(address);
    cpu_.add_breakpoint(static_cast<uint32_t>(address));
  } else if (it != breakpoints_.end()) {
    breakpoints_.erase(it);
    cpu_.remove_breakpoint(static_cast<uint32_t>(address));
  }
  return true;
}

bool GdbServer::set_watchpoint(WatchKind kind, uint64_t address, uint64_t length, bool on) {
  if (length == 0) return false;
  const auto same = [&](const Watch& w) {
    return w.kind == kind && w.address == address && w.length == length;
  };
  if (on) {
    watches_.push_back({kind, address, length});
  } else {
    const auto it = std::find_if(watches_.begin(), watches_.end(), same);
    if (it == watches_.end()) return false;
    watches_.erase(it);
  }
  cpu_.set_watching(!watches_.empty());
  return true;
}

const Device* GdbServer::find_device(const std::string& name) const {
  for (const auto& [n, d] : devices_)
    if (n == name) return d;
  return nullptr;
}

bool GdbServer::register_by_name(const std::string& device, const std::string& reg,
                                 std::string& out) const {
  const Device* d = find_device(device);
  if (!d) {
    out = "no device '" + device + "' in this platform (monitor devices lists them)\n";
    return false;
  }
  // NAME or NAME[INDEX]
  std::string name = reg;
  unsigned index = 0;
  bool indexed = false;
  const size_t bracket = reg.find('[');
  if (bracket != std::string::npos && reg.back() == ']') {
    name = reg.substr(0, bracket);
    const std::string digits = reg.substr(bracket + 1, reg.size() - bracket - 2);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
      out = "'" + reg + "': the index must be a number\n";
      return false;
    }
    index = static_cast<unsigned>(std::stoul(digits));
    indexed = true;
  }
  const RegisterBank& bank = d->registers();
  for (size_t i = 0; i < bank.entries(); ++i) {
    const RegisterInfo& r = bank.table()[i];
    if (name != r.name) continue;
    if (index >= r.count || (indexed && r.count == 1)) {
      out = device + "." + r.name + " has " + std::to_string(r.count) +
            (r.count == 1 ? " element (no index)\n"
                          : " elements (0 to " + std::to_string(r.count - 1) + ")\n");
      return false;
    }
    const uint32_t offset = r.offset + index * r.stride;
    uint32_t value = 0;
    // A write-only register: the bus refuses reads; a debugger sees what was written last.
    const bool readable = bank.peek(offset, value);
    if (!readable) value = bank.get(offset);
    out = device + "." + bank.name_at(offset) + " = " + format_hex(value) +
          (readable ? "\n" : " (write-only: the value last written)\n");
    return true;
  }
  out = device + " has no register '" + name + "' (monitor regs " + device + " lists them)\n";
  return false;
}

std::string GdbServer::device_registers(const Device& device) const {
  const RegisterBank& bank = device.registers();
  const DeviceWindow& w = device_window(device.basename());
  std::ostringstream out;
  for (size_t i = 0; i < bank.entries(); ++i) {
    const RegisterInfo& r = bank.table()[i];
    for (uint32_t k = 0; k < r.count; ++k) {
      const uint32_t offset = r.offset + k * r.stride;
      uint32_t value = 0;
      if (!bank.peek(offset, value)) value = bank.get(offset);  // write-only: last written
      char line[160];
      std::snprintf(line, sizeof line, "%s %-24s = 0x%08x  %-3s %s\n",
                    format_hex(w.base + offset).c_str(), bank.name_at(offset).c_str(), value,
                    to_string(r.access), k == 0 ? r.meaning : "");
      out << line;
    }
  }
  return out.str();
}

bool GdbServer::monitor(const std::string& command, std::string& output) {
  std::istringstream in(command);
  std::string verb, arg, extra;
  in >> verb >> arg >> extra;
  if (!extra.empty()) {
    output = "monitor " + verb + ": one argument\n";
    return false;
  }
  if (verb.empty() || verb == "help") {
    output = kMonitorHelp;
    return true;
  }
  if (verb == "reg") {
    const size_t dot = arg.find('.');
    if (dot == std::string::npos) {
      output = "monitor reg DEVICE.REGISTER (got '" + arg + "')\n";
      return false;
    }
    return register_by_name(arg.substr(0, dot), arg.substr(dot + 1), output);
  }
  if (verb == "regs") {
    const Device* d = find_device(arg);
    if (!d) {
      output = "no device '" + arg + "' in this platform (monitor devices lists them)\n";
      return false;
    }
    output = device_registers(*d);
    return true;
  }
  if (verb == "devices") {
    std::ostringstream out;
    for (const auto& [name, d] : devices_) {
      const DeviceWindow& w = device_window(name);
      out << name << " at " << format_hex(w.base) << ", " << d->registers().entries()
          << " registers: " << w.meaning << "\n";
    }
    output = out.str();
    return true;
  }
  if (verb == "time") {
    std::ostringstream out;
    out << "CPU time " << time_text(cpu_.debug_time()).substr(3)  // drops "at "
        << ", SystemC time " << time_text(sc_core::sc_time_stamp()).substr(3) << ", "
        << cpu_.instructions() << " instructions\n";
    output = out.str();
    return true;
  }
  output = "unknown monitor command '" + verb + "'\n" + kMonitorHelp;
  return false;
}

}  // namespace vp
