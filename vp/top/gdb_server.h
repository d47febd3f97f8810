// The platform as a gdb target (vp/debug/gdb_stub.h): the Cortex-A9's
// registers (core, CPSR, VFP d0-d31 and FPSCR; gdb derives s and q
// registers from them), memory through the CPU's debug transport (DDR and
// every device register, side-effect free), the CPU's breakpoints and
// single step, watchpoints on the CPU's own accesses and on every other bus
// master's at the interconnect, Ctrl-C, and monitor commands that read the
// devices' registers by name from their tables.
//
// The run starts halted (before the firmware's first instruction) and waits
// for gdb on 127.0.0.1:platform.cpu.gdb_port. While gdb has the target
// stopped nothing in the simulation runs; stops do not change what the run
// does or when (vp/cpu/README.md), so its outputs are those of a run
// without gdb.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "vp/bus/device.h"
#include "vp/bus/interconnect.h"
#include "vp/cpu/cortex_a9.h"
#include "vp/debug/gdb_stub.h"
#include "vp/debug/tcp_connection.h"

namespace vp {

class GdbServer : public GdbTarget {
 public:
  using DeviceList = std::vector<std::pair<std::string, Device*>>;
  // Listens at once (a port in use is an error before anything runs).
  // `port_masters`: the interconnect port names with the masters on them.
  GdbServer(uint16_t port, CortexA9& cpu, Interconnect& bus, DeviceList devices,
            std::vector<std::string> port_masters);
  ~GdbServer() override;

  uint16_t port() const { return connection_.port(); }
  // Asked while waiting for gdb to connect: true gives up (slamvp got a signal).
  std::function<bool()> cancelled;
  // The run is over: gdb learns the firmware's exit code, or that the run
  // ended without one (`why`).
  void run_ended(const std::string& why);

  // GdbTarget
  std::string target_xml() const override;
  unsigned register_count() const override;
  unsigned register_bytes(unsigned n) const override;
  void read_register(unsigned n, uint8_t* out) override;
  void write_register(unsigned n, const uint8_t* in) override;
  bool read_memory(uint64_t address, uint8_t* out, size_t length) override;
  bool write_memory(uint64_t address, const uint8_t* in, size_t length) override;
  bool set_breakpoint(uint64_t address, bool on) override;
  bool set_watchpoint(WatchKind kind, uint64_t address, uint64_t length, bool on) override;
  bool monitor(const std::string& command, std::string& output) override;

 private:
  struct Watch {
    WatchKind kind;
    uint64_t address, length;
  };
  struct Hit {
    WatchKind kind;
    uint64_t address;
    std::string message;
  };
  void stopped(CortexA9::DebugStop why);
  // The watch an access of [address, address + size) matches, or nullptr.
  const Watch* match(uint64_t address, uint64_t size, bool write) const;
  void on_bus_response(int port, const tlm::tlm_generic_payload& gp);
  void detach();
  bool register_by_name(const std::string& device, const std::string& reg, std::string& out) const;
  std::string device_registers(const Device& device) const;
  const Device* find_device(const std::string& name) const;

  CortexA9& cpu_;
  Interconnect& bus_;
  DeviceList devices_;
  std::vector<std::string> port_masters_;
  TcpGdbConnection connection_;
  GdbStub stub_;
  std::vector<Watch> watches_;
  std::vector<uint64_t> breakpoints_;
  std::unique_ptr<Hit> hit_;  // the first watched access since the last stop
};

}  // namespace vp
