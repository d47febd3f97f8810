// The platform as the scenario describes it: the AXI interconnect in front of
// the DDR (the ddr3 controller or the fixed-latency model), the camera, the
// registered components the scenario enables (vp/scenario/component_list.h:
// DMA engines, vision IPs), the traffic generators and, with a firmware, the
// CPU with its peripherals. Every device sits at its memory-map window
// (vp/periph/memory_map.h) with its interrupts on the GIC.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <filesystem>
#include <memory>
#include <systemc>
#include <vector>

#include "firmware_reports.h"
#include "gdb_server.h"
#include "vp/bus/interconnect.h"
#include "vp/bus/protocol_checker.h"
#include "vp/bus/router.h"
#include "vp/camera/camera.h"
#include "vp/camera/frame_store.h"
#include "vp/cpu/cortex_a9.h"
#include "vp/kernel/frame_table.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/mem/ddr3_controller.h"
#include "vp/mem/fixed_latency_memory.h"
#include "vp/periph/component.h"
#include "vp/periph/gic/gic.h"
#include "vp/periph/simctrl/simctrl.h"
#include "vp/periph/timer/global_timer.h"
#include "vp/periph/tracemark/tracemark.h"
#include "vp/periph/uart/uart.h"
#include "vp/periph/vdma/vdma.h"
#include "vp/scenario/scenario.h"
#include "vp/traffic/traffic_generator.h"

namespace vp {

class Platform : public sc_core::sc_module, private PlatformContext {
 public:
  // `console`: echo the UART to stdout as the firmware writes it. `output_dir`:
  // where the camera's ground truth goes (empty: nowhere).
  Platform(sc_core::sc_module_name name, const Scenario& scenario, StatsRegistry& stats,
           Tracer& tracer, FrameTable& frames, bool console = false,
           const std::filesystem::path& output_dir = {}, Waves* waves = nullptr);

  // End-of-run bookkeeping (refresh, counter tracks) at simulated time `end`.
  void finish(const sc_core::sc_time& end);

  HostMemory& ddr_storage();
  // TLM debug access to the DDR (transport_dbg): what a debugger or a test sees.
  void debug_read(uint64_t address, uint8_t* data, unsigned length);
  // Why the simulation stopped, if a component stopped it ("firmware_exit").
  std::string stop_reason() const;
  std::string console_text() const { return uart ? uart->text() : std::string(); }
  // software.dump_symbols: each symbol's bytes, as they are in memory now, to DIR/NAME.bin.
  void dump_symbols(const std::filesystem::path& dir);
  // run.dump_tracks: completes tracks.csv and correlations.csv, written
  // into the output directory as the firmware reports them.
  void finish_dumps();

  Interconnect bus;
  GroundTruthRecorder truth;
  std::unique_ptr<Ddr3Controller> ddr3;
  std::unique_ptr<FixedLatencyMemory> fixed_ddr;
  Camera camera;
  std::vector<std::unique_ptr<TrafficGenerator>> traffic;
  std::vector<std::unique_ptr<ProtocolChecker>> checkers;  // with run.protocol_checks
  // With software.firmware: the CPU, its address decoder and the peripherals.
  std::unique_ptr<CortexA9> cpu;
  std::unique_ptr<Router> cpu_bus;
  std::unique_ptr<Uart> uart;
  std::unique_ptr<SimControl> simctrl;
  std::unique_ptr<TraceMarker> tracemark;
  std::unique_ptr<GicLite> gic;
  std::unique_ptr<GlobalTimer> timer;
  std::unique_ptr<GdbServer> gdb;  // with platform.cpu.gdb_port
  // Every device on the CPU's bus (the peripherals with a CPU, then the
  // enabled components), named as the memory map names them.
  GdbServer::DeviceList devices() const;
  // The master on each interconnect port (the port's name where there is none).
  const std::vector<std::string>& masters_on_ports() const { return masters_on_port_; }
  // The registered component `name` if the scenario enables it, else nullptr.
  template <class T>
  T* component(const std::string& name) const {
    return dynamic_cast<T*>(device(name));
  }
  tlm_utils::simple_initiator_socket<Platform> debug_socket;  // to the DDR, debug transport only

 private:
  struct SymbolDump {
    std::string name;
    uint64_t offset;  // in the DDR's storage
    uint32_t size;
  };
  // PlatformContext: what a component's factory may use.
  const Services& services() const override { return services_; }
  const Scenario& scenario() const override { return scenario_; }
  // With camera.delivery: memory, the VDMA's read channel is the stream.
  void subscribe_to_camera(VideoSink& sink) override;
  void subscribe_to_camera_depth(VideoSink& sink) override { camera.subscribe_depth(sink); }
  const Mm2sVideo* memory_video() const override { return mm2s_video_.get(); }
  // camera.delivery: memory: the frames into the store at the top of the DDR.
  void fill_frame_store(const Scenario& s);
  void attach_master(tlm::tlm_initiator_socket<>& socket, const std::string& port,
                     const std::string& master) override;
  unsigned port_bytes(const std::string& port) const override;
  Device* device(const std::string& name) const override;

  void build_cpu(const Scenario& s, bool console);
  void report_fpga(const Scenario& s);
  // A device onto the CPU's bus at its memory-map window, its interrupts into the GIC.
  void attach_device(Device& device);

  // Without a CPU nothing drives the devices' register sockets: each is tied off.
  struct RegisterTieOff : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<RegisterTieOff> socket;
    explicit RegisterTieOff(sc_core::sc_module_name n) : sc_module(n), socket("socket") {}
  };
  std::vector<std::unique_ptr<RegisterTieOff>> tie_offs_;

  const Scenario& scenario_;
  Services services_;
  std::vector<std::pair<std::string, std::unique_ptr<Device>>> components_;  // in build order
  std::unique_ptr<FirmwareReports> reports_;
  std::vector<SymbolDump> dumps_;
  uint64_t ddr_base_ = 0, ddr_size_ = 0;
  std::filesystem::path output_dir_;
  // The frame store at the top of the DDR (no frames without camera.delivery: memory).
  FrameStoreLayout store_;
  std::vector<std::string> masters_on_port_;  // by interconnect port: the master on it
  std::unique_ptr<Mm2sVideo> mm2s_video_;
};

}  // namespace vp
